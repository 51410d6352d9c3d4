//! Which generator command makes which `<model>`.
//!
//! The rule, in order; each step only looks at what the earlier ones left:
//!
//! 1. **By name.** A command whose output is the model's file (the same
//!    path, `\` and `/` alike, any case; else the same file name in another
//!    folder) makes it. When the test's script and the scene's comments
//!    both have one and they disagree, the script's is used, with a note.
//! 2. **By family.** For each primitive family (`sphere`, `box`, `patch`
//!    with `bezier` and `teapot`, …, from the command's primitive and the
//!    model name's prefix), when exactly one unpaired command and exactly
//!    one unpaired model are of that family, they are paired, with a note.
//! 3. **The last one.** When exactly one command and one model are left
//!    unpaired, and the model's name names no other family, they are
//!    paired, with a note.
//!
//! Anything still unpaired is left to the caller: a model file that exists
//! is copied; a name that spells a command (`box_2_3.3d`) is made from it.

use std::path::Path;

use crate::commands::{self, GeneratorCommand};

/// One `<model>` file of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRef {
    /// The file as written in the scene.
    pub written: String,
    /// Line of the `<model>`, 1-based, for notes.
    pub line: usize,
    /// Column of the `<model>`, 1-based, for notes.
    pub col: usize,
}

/// The command chosen for a model, and what to say about the choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Pairing {
    /// The command that makes the model, or `None` when no rule found one.
    pub command: Option<GeneratorCommand>,
    /// What the choice took (a disagreeing comment, an output named
    /// otherwise), one line each, for the report.
    pub notes: Vec<String>,
}

fn norm(s: &str) -> String {
    s.replace('\\', "/")
        .trim_start_matches("./")
        .to_ascii_lowercase()
}

fn file_name(s: &str) -> String {
    let n = norm(s);
    n.rsplit('/').next().unwrap_or(&n).to_string()
}

/// The command in `cmds` (not yet used) that writes `model`: the same
/// path first, else the same file name.
fn by_name(cmds: &[GeneratorCommand], used: &[bool], model: &str) -> Option<usize> {
    let free = |i: &usize| !used[*i];
    (0..cmds.len())
        .filter(free)
        .find(|&i| norm(&cmds[i].output) == norm(model))
        .or_else(|| {
            (0..cmds.len())
                .filter(free)
                .find(|&i| file_name(&cmds[i].output) == file_name(model))
        })
}

/// The family a model's file name names, if any.
fn model_family(written: &str) -> Option<String> {
    let name = Path::new(&written.replace('\\', "/"))
        .file_name()?
        .to_string_lossy()
        .into_owned();
    commands::primitive_from_name(&name).map(str::to_string)
}

/// Pairs every model with a command (or none); `script` and `comments`
/// are the commands of the test's scripts and of the scene's comments.
pub fn pair(
    models: &[ModelRef],
    script: &[GeneratorCommand],
    comments: &[GeneratorCommand],
) -> Vec<Pairing> {
    let mut out: Vec<Pairing> = models
        .iter()
        .map(|_| Pairing {
            command: None,
            notes: Vec::new(),
        })
        .collect();
    let mut used_s = vec![false; script.len()];
    let mut used_c = vec![false; comments.len()];
    // 1. By name.
    for (m, p) in models.iter().zip(out.iter_mut()) {
        let s = by_name(script, &used_s, &m.written);
        let c = by_name(comments, &used_c, &m.written);
        if let Some(i) = s {
            used_s[i] = true;
        }
        if let Some(i) = c {
            used_c[i] = true;
        }
        p.command = match (s, c) {
            (Some(s), Some(c)) => {
                let (s, c) = (&script[s], &comments[c]);
                if !s.same_model(c) {
                    p.notes.push(format!(
                        "{}: the comment's `{}` disagrees with {}'s `{}`; the script wins",
                        c.at(),
                        c.spelled(),
                        s.at(),
                        s.spelled()
                    ));
                }
                Some(s.clone())
            }
            (Some(s), None) => Some(script[s].clone()),
            (None, Some(c)) => Some(comments[c].clone()),
            (None, None) => None,
        };
    }
    // The commands left: the script's, and the comments' that no script
    // command of the same output replaces.
    let mut pool: Vec<GeneratorCommand> = Vec::new();
    for (i, s) in script.iter().enumerate() {
        if !used_s[i] {
            pool.push(s.clone());
        }
    }
    for (i, c) in comments.iter().enumerate() {
        if !used_c[i]
            && !pool
                .iter()
                .any(|s| file_name(&s.output) == file_name(&c.output))
        {
            pool.push(c.clone());
        }
    }
    let mut taken = vec![false; pool.len()];
    let unpaired = |out: &[Pairing]| -> Vec<usize> {
        (0..models.len())
            .filter(|&i| out[i].command.is_none())
            .collect()
    };
    // 2. By family.
    let families: Vec<String> = {
        let mut f: Vec<String> = pool.iter().map(GeneratorCommand::family).collect();
        f.sort();
        f.dedup();
        f
    };
    for fam in families {
        let ms: Vec<usize> = unpaired(&out)
            .into_iter()
            .filter(|&i| model_family(&models[i].written).as_deref() == Some(fam.as_str()))
            .collect();
        let cs: Vec<usize> = (0..pool.len())
            .filter(|&i| !taken[i] && pool[i].family() == fam)
            .collect();
        if let ([m], [c]) = (ms.as_slice(), cs.as_slice()) {
            taken[*c] = true;
            out[*m].notes.push(paired_note(
                &pool[*c],
                &models[*m],
                &format!("the only unpaired {fam} command and {fam} model"),
            ));
            out[*m].command = Some(pool[*c].clone());
        }
    }
    // 3. The last one.
    let ms = unpaired(&out);
    let cs: Vec<usize> = (0..pool.len()).filter(|&i| !taken[i]).collect();
    if let ([m], [c]) = (ms.as_slice(), cs.as_slice()) {
        let fam = model_family(&models[*m].written);
        if fam.is_none() || fam.as_deref() == Some(pool[*c].family().as_str()) {
            out[*m].notes.push(paired_note(
                &pool[*c],
                &models[*m],
                "the only unpaired command and model",
            ));
            out[*m].command = Some(pool[*c].clone());
        }
    }
    out
}

fn paired_note(cmd: &GeneratorCommand, model: &ModelRef, why: &str) -> String {
    format!(
        "{}: `{}` writes {}, not {}; used for the <model> at line {} ({why})",
        cmd.at(),
        cmd.spelled(),
        cmd.output,
        model.written,
        model.line
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cmd(text: &str, line: usize, origin: &str) -> GeneratorCommand {
        let ws: Vec<&str> = text.split_whitespace().collect();
        let mut c = commands::from_words(&ws, line, 1).unwrap();
        c.origin = origin.into();
        c
    }

    fn model(written: &str, line: usize) -> ModelRef {
        ModelRef {
            written: written.into(),
            line,
            col: 5,
        }
    }

    fn chosen(p: &[Pairing]) -> Vec<Option<String>> {
        p.iter()
            .map(|p| p.command.as_ref().map(|c| c.words.join(" ")))
            .collect()
    }

    #[test]
    fn names_pair_first_by_path_then_by_file_name() {
        let comments = [
            cmd("sphere 1 10 10 models/Sphere.3d", 2, "t.xml"),
            cmd("box 2 3 box.3d", 3, "t.xml"),
        ];
        let p = pair(&[model("box.3d", 5), model("sphere.3d", 6)], &[], &comments);
        assert_eq!(
            chosen(&p),
            [
                Some("box 2 3 box.3d".into()),
                Some("sphere 1 10 10 models/Sphere.3d".into())
            ]
        );
        assert!(p.iter().all(|p| p.notes.is_empty()), "{p:?}");
    }

    #[test]
    fn the_script_wins_over_a_disagreeing_comment() {
        let comments = [cmd("sphere 1 10 10 sphere.3d", 2, "test_1_1.xml")];
        let script = [cmd("sphere 1 20 20 sphere.3d", 4, "test_1_1.sh")];
        let p = pair(&[model("sphere.3d", 6)], &script, &comments);
        assert_eq!(chosen(&p), [Some("sphere 1 20 20 sphere.3d".into())]);
        assert_eq!(p[0].notes.len(), 1);
        let n = &p[0].notes[0];
        assert!(
            n.starts_with("test_1_1.xml:2:1:")
                && n.contains("test_1_1.sh:4:1")
                && n.contains("the script wins"),
            "{n}"
        );
        // Agreeing ones say nothing.
        let same = [cmd("sphere 1.0 10 10.0 sphere.3d", 4, "test_1_1.sh")];
        let p = pair(&[model("sphere.3d", 6)], &same, &comments);
        assert!(p[0].notes.is_empty(), "{:?}", p[0].notes);
    }

    #[test]
    fn a_differently_named_output_pairs_by_family() {
        let comments = [
            cmd("patch teapot.patch 10 bezier.3d", 2, "t.xml"),
            cmd("sphere 1 8 8 ball.3d", 3, "t.xml"),
            cmd("box 2 3 box.3d", 4, "t.xml"),
        ];
        let models = [
            model("teapot.3d", 7),
            model("sphere.3d", 8),
            model("box.3d", 9),
        ];
        let p = pair(&models, &[], &comments);
        assert_eq!(
            chosen(&p),
            [
                Some("patch teapot.patch 10 bezier.3d".into()),
                Some("sphere 1 8 8 ball.3d".into()),
                Some("box 2 3 box.3d".into())
            ]
        );
        assert!(
            p[0].notes[0].contains("writes bezier.3d, not teapot.3d")
                && p[0].notes[0].contains("only unpaired patch command"),
            "{:?}",
            p[0].notes
        );
    }

    #[test]
    fn the_last_unpaired_command_and_model_pair() {
        let comments = [cmd("sphere 1 8 8 a.3d", 2, "t.xml")];
        let p = pair(&[model("planet.3d", 7)], &[], &comments);
        assert_eq!(chosen(&p), [Some("sphere 1 8 8 a.3d".into())]);
        assert!(p[0].notes[0].contains("the only unpaired command and model"));
        // ... but not across families the name spells.
        let p = pair(&[model("box.3d", 7)], &[], &comments);
        assert_eq!(chosen(&p), [None]);
    }

    #[test]
    fn ambiguous_pairings_are_left_alone() {
        let comments = [
            cmd("sphere 1 8 8 a.3d", 2, "t.xml"),
            cmd("sphere 2 8 8 b.3d", 3, "t.xml"),
        ];
        let p = pair(
            &[model("sphere_x.3d", 7), model("sphere_y.3d", 8)],
            &[],
            &comments,
        );
        assert_eq!(chosen(&p), [None, None]);
    }
}
