//! The frame-time report of `cena view --report-fps`.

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_and_the_last_line_give_the_same_median() {
        let times = [0.010, 0.020, 0.005, 0.040, 0.010];
        let report = fps_report(&times);
        assert!(
            report.starts_with("frames: 5 timed, median 10.00 ms (100.0 fps)"),
            "{report}"
        );
        assert!(
            report.contains("p95 40.00 ms") && report.contains("max 40.00 ms"),
            "{report}"
        );
        assert_eq!(format!("{:.1}", median_fps(&times).unwrap()), "100.0");
        assert_eq!(median_fps(&[]), None);
        assert!(fps_report(&[]).contains("0 timed"));
    }
}
