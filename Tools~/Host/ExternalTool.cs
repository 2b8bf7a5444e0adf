using System;
using System.Collections.Generic;
using System.Diagnostics;

namespace Rill.Sph.Host
{
    /// <summary>Runs one of the Debian tools the host needs (glslangValidator, img2webp), naming the package when it is missing.</summary>
    public static class ExternalTool
    {
        /// <summary>Runs program with args and returns its standard output; what names the job in the error of a failed run.</summary>
        public static string Run(string program, IEnumerable<string> args, string package, string what)
        {
            var info = new ProcessStartInfo(program) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
            foreach (string a in args) info.ArgumentList.Add(a);
            Process process;
            try
            {
                process = Process.Start(info);
            }
            catch (System.ComponentModel.Win32Exception e)
            {
                throw new InvalidOperationException($"{program} is not installed (apt-get install {package}): {e.Message}");
            }
            // Both pipes are drained at once: a tool that fills one while the other is read would hang.
            var stderr = process.StandardError.ReadToEndAsync();
            string stdout = process.StandardOutput.ReadToEnd();
            process.WaitForExit();
            if (process.ExitCode != 0)
                throw new InvalidOperationException($"{program} failed on {what}:\n{stdout}{stderr.Result}");
            return stdout;
        }
    }
}
