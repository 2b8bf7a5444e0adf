using System.Collections.Generic;
using System.Linq;
using ScottPlot;

namespace Rill.Sph.Host.Validation
{
    /// <summary>The figures of Documentation~/accuracy.md, drawn with ScottPlot.</summary>
    public static class Plots
    {
        const int Width = 720, Height = 480;

        static void Save(Plot plot, string path, string title, string xLabel, string yLabel, Alignment legend)
        {
            plot.Title(title);
            plot.XLabel(xLabel);
            plot.YLabel(yLabel);
            plot.ShowLegend(legend);
            plot.SavePng(path, Width, Height);
        }

        public static void DamBreak(string path, Cases.DamBreakResult run)
        {
            var plot = new Plot();
            var sim = plot.Add.Scatter(run.Front.Select(p => p.T).ToArray(), run.Front.Select(p => p.Z).ToArray());
            sim.LegendText = $"Rill, {run.Particles} particles";
            sim.MarkerSize = 0;
            var mm = plot.Add.ScatterPoints(Experiments.MartinMoyce.Select(p => p.T).ToArray(), Experiments.MartinMoyce.Select(p => p.Z).ToArray());
            mm.LegendText = "Martin & Moyce 1952";
            mm.MarkerShape = MarkerShape.FilledCircle;
            var ko = plot.Add.ScatterPoints(Experiments.KoshizukaOka.Select(p => p.T).ToArray(), Experiments.KoshizukaOka.Select(p => p.Z).ToArray());
            ko.LegendText = "Koshizuka & Oka 1996";
            ko.MarkerShape = MarkerShape.OpenSquare;
            Save(plot, path, "Dam break: surge front", "T = t sqrt(2g/a)", "Z = x / a", Alignment.UpperLeft);
        }

        public static void TankProfile(string path, Cases.TankResult tank)
        {
            var plot = new Plot();
            var sim = plot.Add.ScatterPoints(tank.Profile.Select(p => p.depth).ToArray(), tank.Profile.Select(p => p.pressure).ToArray());
            sim.LegendText = $"Rill, k = {tank.Stiffness}";
            var reference = plot.Add.Scatter(tank.Profile.Select(p => p.depth).ToArray(), tank.Profile.Select(p => p.reference).ToArray());
            reference.LegendText = "rho0 g depth";
            reference.MarkerSize = 0;
            Save(plot, path, "Hydrostatic tank: pressure against depth", "depth below the free surface (m)", "pressure (Pa)", Alignment.UpperLeft);
        }

        public static void TankStiffness(string path, IList<Cases.TankResult> tanks)
        {
            var plot = new Plot();
            double[] k = tanks.Select(t => System.Math.Log10(t.Stiffness)).ToArray();
            var profile = plot.Add.Scatter(k, tanks.Select(t => 100 * t.ProfileError).ToArray());
            profile.LegendText = "pressure profile error (% of rho0 g H)";
            var density = plot.Add.Scatter(k, tanks.Select(t => 100 * t.MeanDensityError).ToArray());
            density.LegendText = "mean density error (%)";
            Save(plot, path, "Hydrostatic tank: error against stiffness", "log10 k (m^2/s^2)", "%", Alignment.UpperRight);
        }

        public static void Energy(string path, Cases.EnergyResult energy)
        {
            var plot = new Plot();
            double[] t = energy.Series.Select(s => s.t).ToArray();
            void Line(string label, IEnumerable<double> values)
            {
                var line = plot.Add.Scatter(t, values.ToArray());
                line.LegendText = label;
                line.MarkerSize = 0;
            }
            Line("kinetic", energy.Series.Select(s => s.kinetic));
            Line("potential", energy.Series.Select(s => s.potential - energy.Series[0].potential));
            Line("internal (equation of state)", energy.Series.Select(s => s.internalEnergy));
            Line("total change", energy.Series.Select(s => s.kinetic + s.potential + s.internalEnergy - energy.Series[0].potential - energy.Series[0].kinetic - energy.Series[0].internalEnergy));
            Save(plot, path, "Inviscid block in a closed box: energy", "t (s)", "J", Alignment.LowerLeft);
        }

        /// <summary>Cost against error, one point per setting and one series per group (method), the Pareto front of all joined, reference points marked.</summary>
        public static void SpeedAgainstError(string path, string title, string errorLabel,
            IList<(double cost, double error, string label, string group)> points, IList<(double cost, double error, string label)> references)
        {
            var plot = new Plot();
            foreach (var group in points.GroupBy(p => p.group))
            {
                var series = plot.Add.ScatterPoints(group.Select(p => System.Math.Log10(p.cost)).ToArray(), group.Select(p => System.Math.Log10(p.error)).ToArray());
                series.LegendText = group.Key;
            }
            var front = Pareto(points.Select(p => (p.cost, p.error, p.label)));
            var line = plot.Add.Scatter(front.Select(p => System.Math.Log10(p.cost)).ToArray(), front.Select(p => System.Math.Log10(p.error)).ToArray());
            line.LegendText = "Pareto front";
            foreach (var r in references)
            {
                var marker = plot.Add.ScatterPoints(new[] { System.Math.Log10(r.cost) }, new[] { System.Math.Log10(r.error) });
                marker.MarkerShape = MarkerShape.FilledDiamond;
                marker.MarkerSize = 10;
                marker.LegendText = r.label;
            }
            Save(plot, path, title, "log10 wall seconds per simulated second", "log10 " + errorLabel, Alignment.UpperRight);
        }

        /// <summary>The points no other point beats on both cost and error, by cost.</summary>
        public static List<(double cost, double error, string label)> Pareto(IEnumerable<(double cost, double error, string label)> points)
        {
            var front = new List<(double cost, double error, string label)>();
            foreach (var p in points.OrderBy(p => p.cost).ThenBy(p => p.error))
                if (front.Count == 0 || p.error < front[front.Count - 1].error)
                    front.Add(p);
            return front;
        }
    }
}
