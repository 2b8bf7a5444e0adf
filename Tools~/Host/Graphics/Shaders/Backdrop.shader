// The host's stand-in for a scene behind the liquid: a chequered floor and back wall of the box, traced
// per pixel, so that pictures show what the surface refracts. Host-only (Tools~ is not imported).
Shader "Hidden/Rill/Host Backdrop"
{
    SubShader
    {
        HLSLINCLUDE
        #include "UnityCG.cginc"

        float4x4 _ClipToWorld;
        float4 _CameraPosition;
        float4 _BoxMin, _BoxMax;
        float _TileSize;

        float4 FullScreen(uint vertexID : SV_VertexID) : SV_POSITION
        {
            float2 uv = float2((vertexID << 1) & 2, vertexID & 2);
            return float4(uv * 2 - 1, 0, 1);
        }

        float3 Chequer(float2 p, float3 light, float3 dark)
        {
            int2 tile = int2(floor(p / _TileSize));
            return ((tile.x + tile.y) & 1) ? light : dark;
        }

        float4 Backdrop(float4 positionCS : SV_POSITION) : SV_Target
        {
            float2 ndc = float2(2 * positionCS.x / _ScreenParams.x - 1, 1 - 2 * positionCS.y / _ScreenParams.y);
            float4 far = mul(_ClipToWorld, float4(ndc, 1, 1));
            float3 d = normalize(far.xyz / far.w - _CameraPosition.xyz);
            float3 o = _CameraPosition.xyz;
            float floorT = d.y < 0 ? (_BoxMin.y - o.y) / d.y : 1e9;
            float wallT = d.z > 0 ? (_BoxMax.z - o.z) / d.z : 1e9;
            float3 colour = float3(0.55, 0.6, 0.66);   // beyond the box
            if (floorT < wallT && floorT < 1e8)
                colour = Chequer((o + floorT * d).xz, float3(0.86, 0.86, 0.84), float3(0.62, 0.63, 0.62));
            else if (wallT < 1e8 && (o + wallT * d).y < _BoxMax.y)
                colour = Chequer((o + wallT * d).xy, float3(0.93, 0.93, 0.92), float3(0.75, 0.76, 0.76));
            return float4(colour, 1);
        }
        ENDHLSL

        Pass
        {
            Name "Backdrop"
            Cull Off
            ZWrite Off
            ZTest Always

            HLSLPROGRAM
            #pragma vertex FullScreen
            #pragma fragment Backdrop
            ENDHLSL
        }
    }
}
