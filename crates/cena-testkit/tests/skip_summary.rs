//! The end of `cargo test --workspace`: how many tests skipped, for each
//! thing the machine lacked, so a newcomer knows what did not run. Under
//! CI's variables (all three `CENA_REQUIRE_*` set) any skip fails the run.
//!
//! A plain `main` (no test harness), so that what it prints is shown, not
//! captured. It reads the tally that the other test binaries of this
//! `cargo test` wrote (`cena_testkit::tally`); cargo runs it after every
//! other package's tests but `cena-texgen`'s, which never skip.

use std::process::ExitCode;

use cena_testkit::{Need, tally};

fn main() -> ExitCode {
    let (skips, file) = tally::this_run();
    tally::remove_stale(file.as_deref());
    if let Some(f) = &file {
        let _ = std::fs::remove_file(f);
    }
    let ci = [Need::Gpu, Need::Display, Need::Course]
        .iter()
        .all(|n| n.required());
    if skips.is_empty() {
        println!("\nskip summary: no test skipped in this run");
        return ExitCode::SUCCESS;
    }
    println!(
        "\nskip summary: {} test(s) skipped in this run",
        skips.len()
    );
    for (missing, n) in tally::totals(&skips) {
        println!("  {n:>4} for lack of {missing}");
        // Each reason once, with the tests it stopped (most share one).
        let mut reasons: Vec<(&str, Vec<&str>)> = Vec::new();
        for s in skips.iter().filter(|s| s.missing == missing) {
            match reasons.iter_mut().find(|(why, _)| *why == s.why) {
                Some((_, tests)) => tests.push(&s.test),
                None => reasons.push((&s.why, vec![&s.test])),
            }
        }
        for (why, tests) in reasons {
            let shown: Vec<&str> = tests.iter().take(4).copied().collect();
            let more = tests.len().saturating_sub(shown.len());
            let more = if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            };
            println!("       {why}\n         ({}{more})", shown.join(", "));
        }
    }
    println!(
        "  (set CENA_REQUIRE_GPU=1, CENA_REQUIRE_DISPLAY=1 or CENA_REQUIRE_COURSE=1 to make \
         those tests fail instead; CONTRIBUTING.md says what each needs)"
    );
    if ci {
        eprintln!("skip summary: every CENA_REQUIRE_* is set, so no test may skip");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
