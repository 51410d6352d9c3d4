//! The generator commands a course test writes in its XML comments, e.g.
//! `<!-- generator cone 1 2 4 3 cone_1_2_4_3.3d -->`.
//!
//! Real comments are imperfect: tests 4_3 to 4_6 write `generator 2 3
//! box_2_3.3d`, with the primitive missing. When the first word is a number
//! the primitive is taken from the output file's name prefix (`box_…`),
//! which every course file follows.

use std::path::{Path, PathBuf};

use cena_source::Source;

/// Primitive names an output file may start with, and the generator word
/// each stands for.
const PREFIXES: &[(&str, &str)] = &[
    ("plane", "plane"),
    ("box", "box"),
    ("sphere", "sphere"),
    ("cone", "cone"),
    ("cube", "box"),
    ("cylinder", "cylinder"),
    ("torus", "torus"),
    ("donut", "torus"),
    ("ring", "ring"),
    ("bezier", "patch"),
    ("patch", "patch"),
    ("teapot", "patch"),
    // The course is Portuguese, and so are some kits' file names.
    ("plano", "plane"),
    ("caixa", "box"),
    ("cubo", "box"),
    ("esfera", "sphere"),
    ("cilindro", "cylinder"),
    ("toro", "torus"),
    ("anel", "ring"),
    ("bule", "patch"),
];

/// Model file extensions a command's output may have.
const MODEL_EXTENSIONS: &[&str] = &[".3d", ".obj", ".ply", ".glb"];

/// One generator command found in a scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratorCommand {
    /// The words after `generator`, the primitive restored if it was missing.
    pub words: Vec<String>,
    /// The output file as written (the last word).
    pub output: String,
    /// Line of the comment (or script line), 1-based, for messages.
    pub line: usize,
    /// Column of the comment (or of the `generator` word in a script),
    /// 1-based, for messages.
    pub col: usize,
    /// What was repaired, if anything, to say in the report.
    pub note: Option<String>,
    /// The file it was found in (the scene, or a script beside it), for
    /// messages; empty until the caller sets it.
    pub origin: PathBuf,
}

impl GeneratorCommand {
    /// `file:line:col` of the command, the file by its name only.
    pub fn at(&self) -> String {
        let name = self
            .origin
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        format!("{name}:{}:{}", self.line, self.col)
    }

    /// `file:line:col` of the command, the file's whole path, for errors.
    pub fn place(&self) -> String {
        format!("{}:{}:{}", self.origin.display(), self.line, self.col)
    }

    /// The command as written after `generator`, for notes.
    pub fn spelled(&self) -> String {
        format!("generator {}", self.words.join(" "))
    }

    /// The primitive family: the generator word, `bezier` read as `patch`.
    pub fn family(&self) -> String {
        let w = self.words[0].to_ascii_lowercase();
        if w == "bezier" { "patch".into() } else { w }
    }

    /// Whether two commands make the same model (the output aside): the
    /// same primitive family and the same parameters, numbers compared as
    /// numbers (`10` is `10.0`).
    pub fn same_model(&self, other: &GeneratorCommand) -> bool {
        let params = |c: &GeneratorCommand| c.words[1..c.words.len() - 1].to_vec();
        let (a, b) = (params(self), params(other));
        self.family() == other.family()
            && a.len() == b.len()
            && a.iter()
                .zip(&b)
                .all(|(x, y)| match (x.parse::<f64>(), y.parse::<f64>()) {
                    (Ok(x), Ok(y)) => x == y,
                    _ => Path::new(x).file_name() == Path::new(y).file_name(),
                })
    }
}

/// Every generator command in the comments of `xml`, in document order.
/// Comments that mention `generator` but name no model output are skipped:
/// they are prose ("use these values as default"), not commands. A comment
/// may hold several commands; the program may be written with a folder or
/// `.exe` (`./generator`, `generator.exe`).
pub fn extract(xml: &str) -> Vec<GeneratorCommand> {
    let mut out = Vec::new();
    let mut rest = 0;
    while let Some(start) = xml[rest..].find("<!--").map(|i| rest + i) {
        let body_start = start + 4;
        let end = xml[body_start..]
            .find("-->")
            .map_or(xml.len(), |i| body_start + i);
        let (line, col) = line_col(xml, start);
        out.extend(parse_comment(&xml[body_start..end], line, col));
        rest = (end + 3).min(xml.len());
    }
    out
}

/// Whether a word runs the generator: its file name is `generator`, with
/// or without `.exe`, in any folder and any case (`./generator`,
/// `..\\build\\Generator.exe`).
pub fn is_generator(word: &str) -> bool {
    let w = word.trim_start_matches('@');
    let name = w
        .rsplit(['/', '\\'])
        .next()
        .unwrap_or(w)
        .to_ascii_lowercase();
    name == "generator" || name == "generator.exe"
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let col = before.rfind('\n').map_or(offset, |nl| offset - nl - 1) + 1;
    (line, col)
}

fn parse_comment(body: &str, line: usize, col: usize) -> Vec<GeneratorCommand> {
    let words: Vec<&str> = body.split_whitespace().collect();
    let starts: Vec<usize> = (0..words.len())
        .filter(|&i| is_generator(words[i]))
        .collect();
    starts
        .iter()
        .enumerate()
        .filter_map(|(k, &at)| {
            let end = starts.get(k + 1).copied().unwrap_or(words.len());
            from_words(&words[at + 1..end], line, col)
        })
        .collect()
}

/// Whether a word names a model file the generator writes.
pub fn is_model_file(word: &str) -> bool {
    let w = word.to_ascii_lowercase();
    MODEL_EXTENSIONS
        .iter()
        .any(|e| w.ends_with(e) && w.len() > e.len())
}

/// The command in the words after `generator`, up to the first model
/// file (the output); `None` when no word names one.
pub fn from_words(after: &[&str], line: usize, col: usize) -> Option<GeneratorCommand> {
    // `cargo run --bin generator -- sphere …`: the words after `--`.
    let after = match after.first() {
        Some(&"--") => &after[1..],
        _ => after,
    };
    let out_at = after.iter().position(|w| is_model_file(w))?;
    if out_at == 0 {
        return None;
    }
    let mut words: Vec<String> = after[..=out_at].iter().map(|w| w.to_string()).collect();
    let output = words.last()?.clone();
    let mut note = None;
    if words.len() > 1
        && words[0].parse::<f64>().is_ok()
        && let Some(primitive) = primitive_from_name(&output)
    {
        note = Some(format!(
            "the command names no primitive; '{primitive}' taken from the file name {output}"
        ));
        words.insert(0, primitive.to_string());
    }
    Some(GeneratorCommand {
        words,
        output,
        line,
        col,
        note,
        origin: PathBuf::new(),
    })
}

/// The generator word an output file's name prefix stands for, if any.
pub fn primitive_from_name(file: &str) -> Option<&'static str> {
    let stem = Path::new(file).file_name()?.to_str()?.to_ascii_lowercase();
    let prefix: String = stem
        .chars()
        .take_while(|c| c.is_ascii_alphabetic())
        .collect();
    PREFIXES
        .iter()
        .find(|(p, _)| *p == prefix)
        .map(|&(_, word)| word)
}

/// The command a course-style model name spells out, for a model that no
/// comment makes and no file provides: `box_2_3.3d` is `box 2 3`,
/// `sphere_1_10_10.3d` is `sphere 1 10 10`, `bezier_10.3d` is
/// `patch teapot.patch 10`. Every word after the prefix must be a number;
/// `line`/`col` are the `<model>`'s, for messages.
pub fn from_file_name(written: &str, line: usize, col: usize) -> Option<GeneratorCommand> {
    let name = Path::new(written).file_name()?.to_str()?;
    let stem = name
        .len()
        .checked_sub(3)
        .filter(|&n| name[n..].eq_ignore_ascii_case(".3d"))
        .map(|n| &name[..n])?;
    let mut parts = stem.split('_');
    let primitive = primitive_from_name(parts.next()?)?;
    let params: Vec<&str> = parts.collect();
    if params.is_empty() || params.iter().any(|p| p.parse::<f64>().is_err()) {
        return None;
    }
    let mut words = vec![primitive.to_string()];
    if primitive == "patch" {
        words.push("teapot.patch".into());
    }
    words.extend(params.iter().map(|p| p.to_string()));
    words.push(written.to_string());
    let spelled = words[..words.len() - 1].join(" ");
    Some(GeneratorCommand {
        note: Some(format!(
            "no generator command in the comments or a script for {written}; `generator {spelled}` read from its name"
        )),
        words,
        output: written.to_string(),
        line,
        col,
        origin: PathBuf::new(),
    })
}

/// Finds a `.patch` file a command names, in `source`: in the test's
/// folder first, then in each folder above it (the course keeps
/// `teapot.patch` at the top).
pub fn find_patch(source: &dyn Source, written: &str, test_dir: &Path) -> Option<PathBuf> {
    let p = Path::new(written);
    if p.is_absolute() {
        return source.is_file(p).then(|| p.to_path_buf());
    }
    test_dir
        .ancestors()
        .map(|dir| dir.join(p))
        .find(|candidate| source.is_file(candidate))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(cmd: &GeneratorCommand) -> Vec<&str> {
        cmd.words.iter().map(String::as_str).collect()
    }

    #[test]
    fn a_plain_command_is_taken_word_for_word() {
        let xml = "<world>\n\t<model file=\"cone_1_2_4_3.3d\" /> \
                   <!-- generator cone 1 2 4 3 cone_1_2_4_3.3d -->\n</world>";
        let cmds = extract(xml);
        assert_eq!(cmds.len(), 1);
        assert_eq!(
            words(&cmds[0]),
            ["cone", "1", "2", "4", "3", "cone_1_2_4_3.3d"]
        );
        assert_eq!(cmds[0].output, "cone_1_2_4_3.3d");
        assert_eq!((cmds[0].line, cmds[0].col), (2, 35));
        assert_eq!(cmds[0].note, None);
    }

    #[test]
    fn a_missing_primitive_comes_from_the_file_name() {
        let cmds = extract("<!-- generator 2 3 box_2_3.3d -->");
        assert_eq!(words(&cmds[0]), ["box", "2", "3", "box_2_3.3d"]);
        assert!(cmds[0].note.as_deref().unwrap().contains("'box'"));
    }

    #[test]
    fn bezier_files_mean_the_patch_primitive() {
        assert_eq!(primitive_from_name("bezier_10.3d"), Some("patch"));
        assert_eq!(primitive_from_name("dir/Sphere_1_8_8.3d"), Some("sphere"));
        assert_eq!(primitive_from_name("thing.3d"), None);
        let cmds = extract("<!-- generator patch teapot.patch 10 bezier_10.3d -->");
        assert_eq!(
            words(&cmds[0]),
            ["patch", "teapot.patch", "10", "bezier_10.3d"]
        );
    }

    #[test]
    fn course_model_names_spell_their_commands() {
        let c = from_file_name("box_2_3.3d", 4, 9).expect("a course name");
        assert_eq!(words(&c), ["box", "2", "3", "box_2_3.3d"]);
        assert_eq!((c.line, c.col), (4, 9));
        assert!(c.note.as_deref().unwrap().contains("generator box 2 3"));
        let c = from_file_name("models/Sphere_0.5_10_10.3D", 1, 1).unwrap();
        assert_eq!(
            words(&c),
            ["sphere", "0.5", "10", "10", "models/Sphere_0.5_10_10.3D"]
        );
        let c = from_file_name("bezier_10.3d", 1, 1).unwrap();
        assert_eq!(words(&c), ["patch", "teapot.patch", "10", "bezier_10.3d"]);
        for not_one in [
            "box.3d",
            "planet_earth.3d",
            "box_2_3.obj",
            "thing_1_2.3d",
            "_1.3d",
        ] {
            assert_eq!(from_file_name(not_one, 1, 1), None, "{not_one}");
        }
    }

    #[test]
    fn several_commands_in_one_comment_and_programs_with_paths() {
        let xml = "<!-- models: ./generator sphere 1 8 8 s.3d\n generator.exe box 2 3 b.3d -->\
                   <!-- cargo run --bin generator -- cone 1 2 4 3 c.3d -->";
        let got: Vec<String> = extract(xml).iter().map(|c| c.words.join(" ")).collect();
        assert_eq!(
            got,
            ["sphere 1 8 8 s.3d", "box 2 3 b.3d", "cone 1 2 4 3 c.3d"]
        );
        assert!(is_generator("..\\build\\Release\\Generator.EXE"));
        assert!(!is_generator("generators"));
    }

    #[test]
    fn prose_comments_are_not_commands() {
        let xml = "<!-- optional, use these values as default-->\
                   <!-- a world can have a camera --><!-- generator without output -->";
        assert!(extract(xml).is_empty());
    }

    #[test]
    fn several_comments_and_an_unclosed_one() {
        let xml = "<!-- generator plane 2 3 plane_2_3.3d --><a/>\
                   <!--generator sphere 1 10 10 sphere_1_10_10.3d";
        let cmds = extract(xml);
        assert_eq!(cmds.len(), 2);
        assert_eq!(cmds[1].output, "sphere_1_10_10.3d");
    }

    #[test]
    fn patch_files_are_found_in_parent_folders() {
        let root = Path::new("course");
        let phase = root.join("phase_3");
        let mut files = cena_source::Memory::new();
        files.insert(phase.join("test_3_1.xml"), b"<world/>".to_vec());
        files.insert(root.join("teapot.patch"), b"1".to_vec());
        assert_eq!(
            find_patch(&files, "teapot.patch", &phase),
            Some(root.join("teapot.patch"))
        );
        files.insert(phase.join("teapot.patch"), b"2".to_vec());
        assert_eq!(
            find_patch(&files, "teapot.patch", &phase),
            Some(phase.join("teapot.patch"))
        );
        assert_eq!(find_patch(&files, "missing.patch", &phase), None);
        // A bare scene name's folder is the empty path: the root of the files.
        assert_eq!(
            find_patch(&files, "teapot.patch", Path::new("")),
            None,
            "only course/teapot.patch exists"
        );
        files.insert("teapot.patch", b"3".to_vec());
        assert_eq!(
            find_patch(&files, "teapot.patch", Path::new("")),
            Some(PathBuf::from("teapot.patch"))
        );
    }
}
