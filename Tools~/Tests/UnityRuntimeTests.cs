using System;
using NUnit.Framework;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The stand-ins of Tools~/UnityRuntime behave as Unity documents: the CPU device's results on
    /// the host mean something only if NativeArray, the job system and Unity.Mathematics do here what
    /// they do in Unity, checks included.
    /// </summary>
    public class UnityRuntimeTests
    {
        struct Fill : IJobParallelFor
        {
            [WriteOnly] public NativeArray<float> Values;
            public int Offset;

            public void Execute(int i) => Values[i + Offset] = i;
        }

        struct Sum : IJob
        {
            [ReadOnly] public NativeArray<float> Values;
            public NativeArray<float> Total;

            public void Execute()
            {
                for (int i = 0; i < Values.Length; i++)
                    Total[0] += Values[i];
            }
        }

        struct WritesItsInput : IJob
        {
            [ReadOnly] public NativeArray<float> Values;

            public void Execute() => Values[0] = 1;
        }

        struct HoldsAReference : IJob
        {
            public float[] Managed;

            public HoldsAReference(float[] managed) => Managed = managed;

            public void Execute() { }
        }

        [Test]
        public void JobsRunInDependencyOrderWhenCompleted()
        {
            using var values = new NativeArray<float>(100, Allocator.Persistent);
            using var total = new NativeArray<float>(1, Allocator.Persistent);
            JobHandle fill = new Fill { Values = values }.Schedule(values.Length, 7);
            new Sum { Values = values, Total = total }.Schedule(fill).Complete();
            Assert.That(total[0], Is.EqualTo(99 * 100 / 2));
        }

        [Test]
        public void AParallelForJobMayWriteOnlyItsOwnIndices()
        {
            using var values = new NativeArray<float>(64, Allocator.Persistent);
            JobHandle handle = new Fill { Values = values, Offset = 1 }.Schedule(values.Length, 8);
            var e = Assert.Throws<IndexOutOfRangeException>(() => handle.Complete());
            Assert.That(e.Message, Does.Contain("restricted IJobParallelFor range"));
        }

        [Test]
        public void AJobMayNotWriteWhatItDeclaresReadOnly()
        {
            using var values = new NativeArray<float>(4, Allocator.Persistent);
            JobHandle handle = new WritesItsInput { Values = values }.Schedule();
            Assert.Throws<InvalidOperationException>(() => handle.Complete());
        }

        [Test]
        public void TheMainThreadMayNotReadWhatAPendingJobWrites()
        {
            using var values = new NativeArray<float>(16, Allocator.Persistent);
            JobHandle handle = new Fill { Values = values }.Schedule(values.Length, 4);
            Assert.Throws<InvalidOperationException>(() => _ = values[3]);
            Assert.Throws<InvalidOperationException>(() => values.Dispose(), "disposing under a pending job");
            handle.Complete();
            Assert.That(values[3], Is.EqualTo(3));
        }

        [Test]
        public void AJobThatRacesAPendingWriterIsRefused()
        {
            using var values = new NativeArray<float>(16, Allocator.Persistent);
            using var total = new NativeArray<float>(1, Allocator.Persistent);
            JobHandle fill = new Fill { Values = values }.Schedule(values.Length, 4);
            Assert.Throws<InvalidOperationException>(() => new Sum { Values = values, Total = total }.Schedule());
            fill.Complete();
        }

        [Test]
        public void EveryCopySeesTheDispose()
        {
            var values = new NativeArray<float>(4, Allocator.Persistent);
            NativeArray<float> copy = values;
            values.Dispose();
            Assert.That(values.IsCreated, Is.False);
            Assert.That(copy.IsCreated, Is.True, "as in Unity, a copy still has its buffer pointer");
            Assert.Throws<ObjectDisposedException>(() => _ = copy[0]);
            Assert.Throws<ObjectDisposedException>(() => copy[0] = 1);
            Assert.Throws<ObjectDisposedException>(() => copy.Dispose());
            Assert.Throws<ObjectDisposedException>(() => values.Dispose());
            Assert.DoesNotThrow(() => default(NativeArray<float>).Dispose(), "Unity returns when nothing was allocated");
        }

        [Test]
        public void ADisposedOrTempContainerCannotBeScheduled()
        {
            var values = new NativeArray<float>(4, Allocator.Persistent);
            values.Dispose();
            Assert.Throws<InvalidOperationException>(() => new Fill { Values = values }.Schedule(4, 1));
            Assert.Throws<InvalidOperationException>(() => new Fill().Schedule(4, 1), "never allocated");
            using var temp = new NativeArray<float>(4, Allocator.Temp);
            Assert.Throws<InvalidOperationException>(() => new Fill { Values = temp }.Schedule(4, 1));
            Assert.Throws<InvalidOperationException>(() => new HoldsAReference(new float[1]).Schedule());
        }

        [Test]
        public void BadArgumentsNameTheParameter()
        {
            var length = Assert.Throws<ArgumentOutOfRangeException>(() => new NativeArray<float>(-1, Allocator.Persistent));
            Assert.That(length.ParamName, Is.EqualTo("length"));
            var allocator = Assert.Throws<ArgumentException>(() => new NativeArray<float>(1, Allocator.None));
            Assert.That(allocator.ParamName, Is.EqualTo("allocator"));
            using var values = new NativeArray<float>(4, Allocator.Persistent);
            var batch = Assert.Throws<ArgumentOutOfRangeException>(() => new Fill { Values = values }.Schedule(4, 0));
            Assert.That(batch.ParamName, Is.EqualTo("innerloopBatchCount"));
            Assert.Throws<IndexOutOfRangeException>(() => _ = values[4]);
        }

        [Test]
        public void MathematicsFollowsUnityMathematics()
        {
            // Unlike System.Math, a NaN operand on either side gives the other operand.
            Assert.That(math.max(1f, float.NaN), Is.EqualTo(1f));
            Assert.That(math.min(1f, float.NaN), Is.EqualTo(1f));
            Assert.That(math.max(float.NaN, 1f), Is.EqualTo(1f));
            Assert.That(math.min(float.NaN, 1f), Is.EqualTo(1f));
            Assert.That(math.clamp(5, 3, 1), Is.EqualTo(3), "clamp is max(lower, min(upper, x))");
            int3 truncated = (int3)math.float3(-1.5f, 2.9f, -0.2f);
            Assert.That((truncated.x, truncated.y, truncated.z), Is.EqualTo((-1, 2, 0)), "toward zero, not floor");
            float3 q = math.float3(1, 4, 9) / math.float3(1, 2, 3) - 2f * math.float3(1, 1, 1);
            Assert.That((q.x, q.y, q.z), Is.EqualTo((-1f, 0f, 1f)));
            Assert.That(math.dot(math.float3(1, 2, 3), math.float3(4, 5, 6)), Is.EqualTo(32f));
            Assert.That(math.floor(-0.5f), Is.EqualTo(-1f));
            float4 v = math.float4(math.float3(1, 2, 3), 4);
            Assert.That((v.xyz.x, v.xyz.y, v.xyz.z, v.w), Is.EqualTo((1f, 2f, 3f, 4f)));
        }
    }
}
