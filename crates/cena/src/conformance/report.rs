//! The run's outputs for people: a text table for the terminal, an HTML
//! page and a PNG sheet of reference | ours | diff.

use std::fmt::Write as _;
use std::path::Path;

use cena_compare::sheet::{FAIL_COLOUR, PASS_COLOUR, SheetRow, make_sheet};

use super::evaluate::{Bars, Outcome};

/// The figures of one outcome, as one short phrase.
pub fn figures(o: &Outcome) -> String {
    match &o.score {
        Ok(s) => s.describe(),
        Err(_) => "-".into(),
    }
}

/// Why a test could not be scored, on one line: `not evaluated:
/// file:line:col: why`.
pub fn not_evaluated(o: &Outcome) -> Option<String> {
    let e = o.score.as_ref().err()?;
    let one_line: Vec<&str> = e.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    Some(format!("not evaluated: {}", one_line.join(" ")))
}

/// The bar a test is held to, as text.
pub fn bar(o: &Outcome, bars: &Bars) -> String {
    match o.case.look() {
        super::discover::Look::Wireframe => format!("F >= {:.2}", bars.min_f_score),
        super::discover::Look::Lit => format!(
            "IoU >= {:.2}, err <= {:.2}",
            bars.min_iou, bars.max_rgb_error
        ),
    }
}

/// Where the client area was found, for the table.
pub fn client(o: &Outcome) -> String {
    o.area.map_or("-".into(), |a| a.describe())
}

/// Whether the reference shows the axes, for the table.
pub fn axes(o: &Outcome) -> &'static str {
    match o.axes {
        Some(a) if a.shown => "yes",
        Some(_) => "no",
        None => "-",
    }
}

fn verdict(o: &Outcome, bars: &Bars) -> &'static str {
    if o.passes(bars) { "PASS" } else { "FAIL" }
}

/// The summary line: how many met their bar, and how many could not be
/// scored at all.
pub fn summary(outcomes: &[Outcome], bars: &Bars) -> String {
    let passed = outcomes.iter().filter(|o| o.passes(bars)).count();
    let unscored = outcomes.iter().filter(|o| o.score.is_err()).count();
    let mut s = format!("{passed} of {} tests met their bar", outcomes.len());
    if unscored > 0 {
        s.push_str(&format!("; {unscored} not evaluated"));
    }
    s
}

/// The terminal table: one line per test (its figures, or why it could
/// not be scored), then the notes below it.
pub fn table(outcomes: &[Outcome], bars: &Bars) -> String {
    let name_w = outcomes
        .iter()
        .map(|o| o.case.name.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let client_w = outcomes
        .iter()
        .map(|o| client(o).len())
        .max()
        .unwrap_or(6)
        .max(12);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<name_w$}  {:<5}  {:<client_w$}  {:<4}  {:<7}  {:<28}  {:<24}  result",
        "test", "phase", "client area", "axes", "time", "figures", "bar"
    );
    for o in outcomes {
        let phase = o.case.phase.map_or("-".into(), |p| p.to_string());
        if let Some(why) = not_evaluated(o) {
            let _ = writeln!(s, "{:<name_w$}  {:<5}  {why}", o.case.name, phase);
            continue;
        }
        let _ = writeln!(
            s,
            "{:<name_w$}  {:<5}  {:<client_w$}  {:<4}  {:<7}  {:<28}  {:<24}  {}",
            o.case.name,
            phase,
            client(o),
            axes(o),
            format!("{}", o.time),
            figures(o),
            bar(o, bars),
            verdict(o, bars)
        );
    }
    for o in outcomes {
        for n in &o.notes {
            let _ = writeln!(s, "{}: note: {n}", o.case.name);
        }
    }
    let _ = writeln!(s, "{}", summary(outcomes, bars));
    s
}

/// The sheet: per test a label and reference | ours | diff, each shrunk by
/// `shrink`.
pub fn sheet(outcomes: &[Outcome], bars: &Bars, shrink: u32) -> cena_compare::RgbaImage {
    let rows: Vec<SheetRow> = outcomes
        .iter()
        .filter_map(|o| {
            let p = o.pictures.as_ref()?;
            Some(SheetRow {
                label: format!("{}  {}  {}", o.case.name, figures(o), verdict(o, bars)),
                label_colour: if o.passes(bars) {
                    PASS_COLOUR
                } else {
                    FAIL_COLOUR
                },
                cells: vec![p.reference.clone(), p.ours.clone(), p.diff.clone()],
            })
        })
        .collect();
    make_sheet(&["REFERENCE", "CENA", "DIFF"], &rows, shrink)
}

/// Writes `index.html`: the table, then each test's three images, linked
/// by relative paths so the folder can be moved or served as is.
pub fn write_html(
    out_dir: &Path,
    outcomes: &[Outcome],
    bars: &Bars,
    device: &str,
) -> anyhow::Result<()> {
    let mut h = String::new();
    h.push_str(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>cena conformance</title>\n\
         <style>body{font-family:sans-serif;background:#222;color:#ddd}\
         table{border-collapse:collapse}td,th{padding:2px 10px;text-align:left}\
         .PASS{color:#7e7}.FAIL{color:#f77}img{width:256px;image-rendering:pixelated;margin:2px}\
         </style></head><body>\n<h1>cena conformance</h1>\n",
    );
    let _ = writeln!(
        h,
        "<p>Rendered on {}. Diffs: wireframes grey = matched within 2 px, red = reference \
         line we miss, green = our line the reference lacks; lit scenes grey brightening with \
         the colour error, red = only the reference covers, green = only we cover.</p>",
        esc(device)
    );
    h.push_str(
        "<table><tr><th>test</th><th>client area</th><th>axes</th><th>time</th>\
         <th>figures</th><th>bar</th><th>result</th></tr>\n",
    );
    for o in outcomes {
        let n = esc(&o.case.name);
        if let Some(why) = not_evaluated(o) {
            let _ = writeln!(
                h,
                "<tr><td><a href=\"#{n}\">{n}</a></td><td colspan=\"6\" class=\"FAIL\">{}</td></tr>",
                esc(&why)
            );
            continue;
        }
        let v = verdict(o, bars);
        let _ = writeln!(
            h,
            "<tr><td><a href=\"#{n}\">{n}</a></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td class=\"{v}\">{v}</td></tr>",
            esc(&client(o)),
            axes(o),
            o.time,
            esc(&figures(o)),
            esc(&bar(o, bars)),
        );
    }
    h.push_str("</table>\n<p><a href=\"sheet.png\">All tests on one sheet (PNG)</a></p>\n");
    for o in outcomes {
        let n = esc(&o.case.name);
        let _ = writeln!(h, "<h2 id=\"{n}\">{n}</h2>");
        if let Some(why) = not_evaluated(o) {
            let _ = writeln!(h, "<p class=\"FAIL\">{}</p>", esc(&why));
        }
        for note in &o.notes {
            let _ = writeln!(h, "<p>{}</p>", esc(note));
        }
        for (file, alt) in [
            ("reference.png", "reference"),
            ("actual.png", "cena"),
            ("diff.png", "diff"),
        ] {
            if out_dir.join(&o.case.name).join(file).is_file() {
                let _ = writeln!(h, "<img src=\"{n}/{file}\" alt=\"{alt}\" title=\"{alt}\">");
            }
        }
    }
    h.push_str("</body></html>\n");
    Ok(cena_compare::write_bytes_atomic(
        &out_dir.join("index.html"),
        h.as_bytes(),
    )?)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::conformance::discover::TestCase;
    use crate::conformance::evaluate::Score;
    use cena_compare::{LineScore, SurfaceScore};

    fn outcome(name: &str, phase: u32, score: Result<Score, String>) -> Outcome {
        Outcome {
            time: 0.0,
            case: TestCase {
                name: name.into(),
                xml: format!("{name}.xml").into(),
                phase: Some(phase),
                reference: None,
            },
            score,
            area: None,
            axes: None,
            render_size: (512, 512),
            pictures: None,
            written: Default::default(),
            notes: vec![],
        }
    }

    fn lines(f: f64) -> Score {
        Score::Lines(LineScore {
            precision: f,
            recall: f,
            f_score: f,
            ours_pixels: 10,
            reference_pixels: 10,
        })
    }

    #[test]
    fn the_table_has_a_row_per_test_and_a_verdict_each() {
        let bars = Bars::default();
        let surface = Score::Surface(SurfaceScore {
            iou: 0.95,
            mean_rgb_error: 0.09,
            ours_pixels: 1,
            reference_pixels: 1,
        });
        let outs = vec![
            outcome("test_1_1", 1, Ok(lines(0.9))),
            outcome("test_1_2", 1, Ok(lines(0.8))),
            outcome("test_4_1", 4, Ok(surface)),
            outcome("test_4_2", 4, Err("no reference".into())),
        ];
        let t = table(&outs, &bars);
        let rows: Vec<&str> = t.lines().collect();
        assert!(
            rows[1].starts_with("test_1_1") && rows[1].ends_with("PASS"),
            "{t}"
        );
        assert!(rows[2].ends_with("FAIL"), "{t}");
        assert!(
            rows[3].contains("IoU 0.950  err 0.090") && rows[3].ends_with("FAIL"),
            "{t}"
        );
        assert!(
            rows[4].starts_with("test_4_2") && rows[4].ends_with("not evaluated: no reference"),
            "{t}"
        );
        assert!(
            t.ends_with("1 of 4 tests met their bar; 1 not evaluated\n"),
            "{t}"
        );
    }

    #[test]
    fn a_test_not_evaluated_is_one_line_naming_why() {
        let bars = Bars::default();
        let why = "kit/test_9_1.xml:4:7: malformed XML:\n  expected 'models'\n";
        let outs = vec![outcome("test_9_1", 9, Err(why.into()))];
        let t = table(&outs, &bars);
        let row = t.lines().nth(1).unwrap();
        assert_eq!(
            row,
            "test_9_1  9      not evaluated: kit/test_9_1.xml:4:7: malformed XML: expected 'models'"
        );
        assert!(
            t.ends_with("0 of 1 tests met their bar; 1 not evaluated\n"),
            "{t}"
        );
    }

    #[test]
    fn html_escapes_what_it_shows() {
        let dir = tempfile::tempdir().unwrap();
        let outs = vec![outcome("test_1_1", 1, Err("<bad> & \"worse\"".into()))];
        write_html(dir.path(), &outs, &Bars::default(), "gpu <x>").unwrap();
        let h = std::fs::read_to_string(dir.path().join("index.html")).unwrap();
        assert!(h.contains("&lt;bad&gt; &amp; &quot;worse&quot;"), "{h}");
        assert!(h.contains("gpu &lt;x&gt;"));
        assert!(!h.contains("<bad>"));
    }
}
