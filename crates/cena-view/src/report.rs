//! The lines that `cena bench` and `cena view --report-fps` share, so the
//! headless and the window's report read alike (and scripts can read
//! either).

use std::time::Duration;

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// `cpu per frame: T ms (scene E + prepare P + encode C); N ns per
/// instance`: a frame's CPU parts, and evaluation plus preparation per
/// instance.
pub fn cpu_line(eval: Duration, prepare: Duration, encode: Duration, instances: usize) -> String {
    let per_instance = (eval + prepare).as_secs_f64() * 1e9 / instances.max(1) as f64;
    format!(
        "cpu per frame: {:.3} ms (scene {:.3} + prepare {:.3} + encode {:.3}); {per_instance:.0} ns per instance",
        ms(eval + prepare + encode),
        ms(eval),
        ms(prepare),
        ms(encode),
    )
}

/// `gpu per frame: median … ms over N timed frames (timestamp queries)`,
/// or why there is none (`has_timer`: the adapter has timestamp queries),
/// with the median itself for callers that relate it to the frame.
pub fn gpu_line(times: &[Duration], has_timer: bool) -> (String, Option<Duration>) {
    let mut sorted = times.to_vec();
    sorted.sort();
    match sorted.get(sorted.len().saturating_sub(1) / 2) {
        Some(&median) => (
            format!(
                "gpu per frame: median {:.3} ms over {} timed frames (timestamp queries)",
                ms(median),
                sorted.len()
            ),
            Some(median),
        ),
        None if has_timer => (
            "gpu per frame: not measured (no timestamp came back)".into(),
            None,
        ),
        None => (
            "gpu per frame: not measured (this adapter has no timestamp queries)".into(),
            None,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cpu_and_gpu_lines() {
        let us = Duration::from_micros;
        assert_eq!(
            cpu_line(us(200), us(300), us(400), 4),
            "cpu per frame: 0.900 ms (scene 0.200 + prepare 0.300 + encode 0.400); 125000 ns per instance"
        );
        let (line, median) = gpu_line(&[us(3000), us(1000), us(2000)], true);
        assert_eq!(
            line,
            "gpu per frame: median 2.000 ms over 3 timed frames (timestamp queries)"
        );
        assert_eq!(median, Some(us(2000)));
        assert!(gpu_line(&[], false).0.contains("no timestamp queries"));
        assert!(gpu_line(&[], true).0.contains("no timestamp came back"));
    }
}
