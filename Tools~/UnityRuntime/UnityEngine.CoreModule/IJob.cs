// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Jobs.IJob.html
namespace Unity.Jobs
{
    public interface IJob
    {
        void Execute();
    }
}
