//! The frame-time report of `cena view --report-fps`.

use std::time::Duration;

use cena_render::FrameStats;

/// Frames per second of the median frame time, as `cena bench` reports it.
pub fn median_fps(times: &[f32]) -> Option<f32> {
    let mut sorted: Vec<f32> = times.iter().copied().filter(|t| *t > 0.0).collect();
    sorted.sort_by(f32::total_cmp);
    let median = *sorted.get(sorted.len().checked_sub(1)? / 2)?;
    Some(1.0 / median)
}

/// `frames: N timed, median X ms (Y fps), p95 Z ms, mean …, min …, max …`
/// over wall-clock frame times: the median and p95 `cena bench` gives, so
/// the window's report and the headless one read alike.
pub fn fps_report(times: &[f32]) -> String {
    let mut sorted: Vec<f32> = times.to_vec();
    sorted.sort_by(f32::total_cmp);
    let Some(&max) = sorted.last() else {
        return "frames: 0 timed (the first frame is not counted)".to_string();
    };
    let at = |q: f32| sorted[((sorted.len() - 1) as f32 * q).round() as usize];
    let median = sorted[(sorted.len() - 1) / 2];
    let mean = sorted.iter().sum::<f32>() / sorted.len() as f32;
    let fps = |t: f32| if t > 0.0 { 1.0 / t } else { 0.0 };
    format!(
        "frames: {} timed, median {:.2} ms ({:.1} fps), p95 {:.2} ms, mean {:.2} ms, min {:.2} ms, max {:.2} ms",
        sorted.len(),
        median * 1000.0,
        fps(median),
        at(0.95) * 1000.0,
        mean * 1000.0,
        sorted[0] * 1000.0,
        max * 1000.0
    )
}

/// One frame's CPU time, by part.
#[derive(Debug, Clone, Copy, Default)]
pub struct CpuTime {
    /// Evaluating the scene's transforms.
    pub eval: Duration,
    /// The renderer preparing the frame.
    pub prepare: Duration,
    /// Encoding the draw calls.
    pub encode: Duration,
}

/// `cpu per frame: …` (the mean of each part over the timed frames,
/// [`crate::report::cpu_line`]) and the last frame's counts:
/// instances, triangles and draw calls drawn and culled.
pub fn cpu_report(times: &[CpuTime], instances: usize, last: &FrameStats) -> String {
    let n = times.len().max(1) as u32;
    let mean = |f: fn(&CpuTime) -> Duration| times.iter().map(f).sum::<Duration>() / n;
    format!(
        "{}\n\
         instances: {} drawn, {} culled; triangles: {} drawn, {} culled; draw calls: {} models + {} overlays",
        crate::report::cpu_line(
            mean(|t| t.eval),
            mean(|t| t.prepare),
            mean(|t| t.encode),
            instances
        ),
        last.instances_drawn,
        last.instances_culled,
        last.triangles,
        last.triangles_culled,
        last.draw_calls,
        last.overlay_draw_calls,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cpu_report_gives_means_and_counts() {
        let t = |e, p, c| CpuTime {
            eval: Duration::from_micros(e),
            prepare: Duration::from_micros(p),
            encode: Duration::from_micros(c),
        };
        let stats = FrameStats {
            instances_drawn: 3,
            instances_culled: 1,
            triangles: 300,
            triangles_culled: 100,
            draw_calls: 2,
            overlay_draw_calls: 1,
            ..FrameStats::default()
        };
        let report = cpu_report(&[t(100, 200, 300), t(300, 400, 500)], 4, &stats);
        assert!(
            report.starts_with(
                "cpu per frame: 0.900 ms (scene 0.200 + prepare 0.300 + encode 0.400); 125000 ns per instance"
            ),
            "{report}"
        );
        assert!(
            report.ends_with(
                "instances: 3 drawn, 1 culled; triangles: 300 drawn, 100 culled; draw calls: 2 models + 1 overlays"
            ),
            "{report}"
        );
    }
}
