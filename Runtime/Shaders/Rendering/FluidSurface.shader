// Screen-space liquid (FluidSurface.hlsl), one pass per step, drawn by FluidRenderer's Surface mode:
// impostor depth and thickness with DrawProcedural (6 vertices per particle), then full-screen
// triangles for the two filter directions and the shading. The command buffer (Built-in) or the
// renderer feature (URP) binds the render targets; nothing here depends on the pipeline.
Shader "Hidden/Rill/Fluid Surface"
{
    SubShader
    {
        Tags { "RenderType" = "Transparent" "Queue" = "Transparent" }

        HLSLINCLUDE
        #pragma target 4.5

        #include "UnityCG.cginc"
        #include "FluidSurface.hlsl"

        ImpostorVaryings Impostor(uint vertexID : SV_VertexID)
        {
            return ImpostorVertex(vertexID, UNITY_MATRIX_V, UNITY_MATRIX_P);
        }

        float4 FullScreen(uint vertexID : SV_VertexID) : SV_POSITION
        {
            return FullScreenVertex(vertexID);
        }
        ENDHLSL

        Pass
        {
            Name "Depth"
            Cull Off

            HLSLPROGRAM
            #pragma vertex Impostor
            #pragma fragment Depth

            float Depth(ImpostorVaryings i, out float depth : SV_Depth) : SV_Target
            {
                return ImpostorDepth(i, UNITY_MATRIX_P, depth);
            }
            ENDHLSL
        }

        Pass
        {
            Name "Thickness"
            Cull Off
            ZWrite Off
            ZTest Always
            Blend One One

            HLSLPROGRAM
            #pragma vertex Impostor
            #pragma fragment Thickness

            float Thickness(ImpostorVaryings i) : SV_Target
            {
                return ImpostorThickness(i);
            }
            ENDHLSL
        }

        Pass
        {
            Name "Smooth"
            Cull Off
            ZWrite Off
            ZTest Always

            HLSLPROGRAM
            #pragma vertex FullScreen
            #pragma fragment Smooth

            float Smooth(float4 positionCS : SV_POSITION) : SV_Target
            {
                // Pixels per metre at unit eye depth: half the screen height times the projection's y scale.
                return NarrowRangeFilter(int2(positionCS.xy), 0.5 * _ScreenParams.y * abs(UNITY_MATRIX_P[1][1]));
            }
            ENDHLSL
        }

        Pass
        {
            Name "Shade"
            Cull Off
            ZWrite Off
            ZTest Always

            HLSLPROGRAM
            #pragma vertex FullScreen
            #pragma fragment Shade

            float4 Shade(float4 positionCS : SV_POSITION) : SV_Target
            {
                return ShadeSurface(positionCS, UNITY_MATRIX_V, UNITY_MATRIX_P, _ScreenParams.xy);
            }
            ENDHLSL
        }
    }
}
