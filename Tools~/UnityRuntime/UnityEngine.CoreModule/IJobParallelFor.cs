// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Jobs.IJobParallelFor.html
namespace Unity.Jobs
{
    public interface IJobParallelFor
    {
        void Execute(int index);
    }
}
