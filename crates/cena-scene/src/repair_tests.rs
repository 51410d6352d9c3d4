//! Tests of the repairs of broken XML: what each repair writes, and the
//! places its warnings name.

use super::*;
use crate::xml::parse;
use std::path::Path;

fn repaired(text: &str) -> (String, Vec<Warning>) {
    repair(&SourceText::new(Path::new("a.xml"), text.into()))
}

/// `may_repair` is `false` only where the repair changes nothing.
fn check_may_repair(text: &str) {
    let (fixed, w) = repaired(text);
    if !may_repair(text) {
        assert_eq!(fixed, text, "may_repair said no repair");
        assert!(w.is_empty(), "{text}: {w:?}");
    }
    if fixed != text {
        assert!(may_repair(text), "{text}");
    }
}

#[test]
fn may_repair_is_false_only_where_nothing_is_repaired() {
    let plain = "<world>\n  <group><transform><translate x=\"1\" y='-2' z=\"0\"/></transform>\
                 <models><model file=\"a/b.3d\"/></models></group>\n</world>\n";
    assert!(!may_repair(plain));
    for text in [
        plain,
        "<a><>\n</a>",
        "<a><!-- x -- y --></a>",
        "<a><!--- x ---></a>",
        "<a x=1/>",
        "<a x = \"1\"/>",
        "<a x=\"1\" / >",
        "<a x=\"1\"//>",
        "<a x=\"1\"/\t>",
        "\n\n<?xml version=\"1.0\"?><a/>",
        "<!-- c --><?xml version=\"1.0\"?><a/>",
        "<a k=\"/ >\"/>",
        "<a>x=1 y=2</a>",
        "<a x=\"1\" y=/>",
        "<a x=",
        "<a/",
        "<a x=\"1\"/ ",
        "<a>é=</a>",
    ] {
        check_may_repair(text);
    }
    // Every scene of the bad-input and lenient corpora.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests");
    let mut n = 0;
    for dir in ["bad", "lenient"] {
        for e in std::fs::read_dir(root.join(dir)).unwrap() {
            let path = e.unwrap().path();
            if path.extension().is_some_and(|x| x == "xml")
                && let Ok(text) = std::fs::read_to_string(&path)
            {
                check_may_repair(&text);
                n += 1;
            }
        }
    }
    assert!(n > 10, "{n} files");
}

#[test]
fn spaced_and_doubled_slashes_end_an_empty_element() {
    let text = "<world>\n<model file=\"a/b.3d\" / >\n<point x=\"1\"//>\n<c k='/ >'/></world>";
    let (fixed, warnings) = repaired(text);
    assert_eq!(fixed.len(), text.len(), "offsets are kept");
    assert!(fixed.contains("<model file=\"a/b.3d\"  />"), "{fixed}");
    assert!(fixed.contains("<point x=\"1\" />"), "{fixed}");
    assert!(
        fixed.contains("<c k='/ >'/>"),
        "a quoted value is untouched: {fixed}"
    );
    let places: Vec<_> = warnings.iter().map(|w| (w.span.line, w.span.col)).collect();
    assert_eq!(places, [(2, 22), (3, 13)], "{warnings:?}");
    let src = SourceText::new(Path::new("a.xml"), text.into());
    assert!(parse(&src, &fixed).is_ok(), "the mended text parses");
}

#[test]
fn empty_tag_is_blanked_but_comments_are_kept() {
    let s = SourceText::new(Path::new("a.xml"), "<a><!-- <> --><>\n</a>".into());
    let (fixed, w) = repair(&s);
    assert_eq!(fixed, "<a><!-- <> -->  \n</a>");
    assert_eq!(w.len(), 1);
    assert_eq!((w[0].span.line, w[0].span.col), (1, 15));
    assert!(parse(&s, &fixed).is_ok());
}

#[test]
fn dashes_xml_forbids_in_comments_become_spaces() {
    let cases = [
        (
            "<!-- ---------------- planets ---------------- -->",
            "<!--                  planets                  -->",
        ),
        (
            "<!-- models -- made with the generator -->",
            "<!-- models    made with the generator -->",
        ),
        ("<!--- x --->", "<!--- x  -->"),
        (
            "<!-- generator sphere 1 10 10 sphere.3d --->",
            "<!-- generator sphere 1 10 10 sphere.3d  -->",
        ),
    ];
    for (written, expected) in cases {
        let text = format!("<a>\n  {written}\n</a>");
        let (fixed, w) = repaired(&text);
        assert_eq!(fixed, format!("<a>\n  {expected}\n</a>"), "for {written}");
        assert_eq!(fixed.len(), text.len());
        assert_eq!(w.len(), 1, "one warning for {written}: {w:?}");
        assert_eq!((w[0].span.line, w[0].span.col), (2, 3), "{written}");
        let s = SourceText::new(Path::new("a.xml"), text.clone());
        assert!(parse(&s, &fixed).is_ok(), "{fixed}");
    }
}

#[test]
fn single_dashes_and_valid_comments_are_untouched() {
    for text in [
        "<a><!-- rotate -90 about x-axis --><!---x--><!----></a>",
        "<a><!-- é — ü - x --></a>",
        "<a><![CDATA[ -- ]]><?pi -- ?></a>",
        "<a><!-- unclosed -- ",
    ] {
        let (fixed, w) = repaired(text);
        assert_eq!(fixed, text);
        assert!(w.is_empty(), "{text}: {w:?}");
    }
}

/// `line:col message` of each warning.
fn places(w: &[Warning]) -> Vec<String> {
    w.iter()
        .map(|w| format!("{}:{} {}", w.span.line, w.span.col, w.message))
        .collect()
}

#[test]
fn unquoted_values_are_quoted_and_placed() {
    let text = "<world>\n  <rotate angle=-90 x=\"1\" y = 0 z=1/>\n\
                <model file=models/sphere.3d/><point x=1//><c k=it's /></world>";
    let src = SourceText::new(Path::new("a.xml"), text.into());
    let (fixed, w) = repair(&src);
    assert!(
        fixed.contains("<rotate angle=\"-90\" x=\"1\" y = \"0\" z=\"1\"/>"),
        "{fixed}"
    );
    assert!(
        fixed.contains("<model file=\"models/sphere.3d\"/>"),
        "{fixed}"
    );
    assert!(fixed.contains("<point x=\"1\" />"), "{fixed}");
    assert!(fixed.contains("<c k=\"it's\" />"), "{fixed}");
    assert_eq!(
        places(&w),
        [
            "2:17 unquoted value of `angle` read as angle=\"-90\" (XML needs quotes around attribute values)",
            "2:31 unquoted value of `y` read as y=\"0\" (XML needs quotes around attribute values)",
            "2:35 unquoted value of `z` read as z=\"1\" (XML needs quotes around attribute values)",
            "3:13 unquoted value of `file` read as file=\"models/sphere.3d\" (XML needs quotes around attribute values)",
            "3:40 unquoted value of `x` read as x=\"1\" (XML needs quotes around attribute values)",
            "3:41 `//>` read as `/>` (an empty element ends with `/>`)",
            "3:49 unquoted value of `k` read as k=\"it's\" (XML needs quotes around attribute values)",
        ]
    );
    let doc = parse(&src, &fixed).expect("the mended text parses");
    // Every node is placed where the user wrote it.
    for n in doc.descendants().filter(|n| n.is_element()) {
        let sp = src.span_at(n.range().start);
        let line = text.lines().nth(sp.line as usize - 1).unwrap();
        let at: String = line.chars().skip(sp.col as usize - 1).collect();
        assert!(
            at.starts_with(&format!("<{}", n.tag_name().name())),
            "{sp}: {at}"
        );
        for a in n.attributes() {
            let sp = src.span_at(a.range().start);
            let line = text.lines().nth(sp.line as usize - 1).unwrap();
            let at: String = line.chars().skip(sp.col as usize - 1).collect();
            assert!(at.starts_with(a.name()), "{} at {sp}: {at}", a.name());
        }
    }
}

#[test]
fn a_value_with_a_double_quote_gets_single_quotes_and_one_with_both_is_left() {
    let (fixed, w) = repaired("<a b=say\"hi\" c=x'y\"z/>");
    assert!(fixed.starts_with("<a b='say\"hi\"' c=x'y\"z/>"), "{fixed}");
    assert_eq!(w.len(), 1, "{w:?}");
}

#[test]
fn quoted_values_and_text_are_untouched() {
    for text in [
        "<a x=\"1\" y='2' z = \"a=b c\"/>",
        "<a>x=1 y=2</a>",
        "<a><!-- x=1 --><?pi x=1?><![CDATA[x=1]]></a>",
        "<a x=",
        "<a x=\"1\" y=/>",
    ] {
        let (fixed, w) = repaired(text);
        assert_eq!(fixed, text);
        assert!(w.is_empty(), "{text}: {w:?}");
    }
}

#[test]
fn errors_after_a_quoted_value_keep_their_place() {
    // The error is after two inserted quotes on the same line.
    let text = "<world>\n<scale x=2 y=\"1\"></world>";
    let src = SourceText::new(Path::new("a.xml"), text.into());
    let (fixed, _) = repair(&src);
    let e = parse(&src, &fixed).unwrap_err().to_string();
    let col = text.lines().nth(1).unwrap().find("</world>").unwrap() + 1;
    assert!(e.starts_with(&format!("a.xml:2:{col}: ")), "{e}");
}

#[test]
fn whitespace_before_the_declaration_is_dropped_and_placed() {
    for (text, at, what) in [
        (
            "\n\n<?xml version=\"1.0\"?>\n<world/>",
            "3:1",
            "2 blank lines",
        ),
        ("\r\n  <?xml version='1.0'?><world/>", "2:3", "1 blank line"),
        ("  \t<?xml version=\"1.0\"?><world/>", "1:4", "whitespace"),
        (
            "\n\u{feff}<?xml version=\"1.0\"?><world/>",
            "2:2",
            "1 blank line and a byte-order mark",
        ),
    ] {
        let src = SourceText::new(Path::new("a.xml"), text.into());
        let (fixed, w) = repair(&src);
        assert!(fixed.starts_with("<?xml"), "{fixed:?}");
        assert_eq!(
            places(&w),
            [format!(
                "{at} the `<?xml …?>` declaration comes after {what}, but XML forbids \
                 anything before it; read as if it came first"
            )],
            "{text:?}"
        );
        let doc = parse(&src, &fixed).expect("parses");
        let root = src.span_at(doc.root_element().range().start);
        let want = text.find("<world").unwrap();
        let shown = SourceText::new(Path::new("a.xml"), text.into()).span_at(want);
        assert_eq!((root.line, root.col), (shown.line, shown.col), "{text:?}");
    }
}

#[test]
fn a_bad_declaration_after_blank_lines_is_reported_where_it_is() {
    let text = "\n\n<?xml version=\"1.0\" encoding=UTF-8?>\n<world/>";
    let src = SourceText::new(Path::new("a.xml"), text.into());
    let (fixed, _) = repair(&src);
    let e = parse(&src, &fixed).unwrap_err().to_string();
    assert!(e.starts_with("a.xml:3:"), "{e}");
}

#[test]
fn a_declaration_after_a_comment_is_blanked() {
    let text = "<!-- scene 1 -->\n<?xml version=\"1.0\"?>\n<world/>";
    let src = SourceText::new(Path::new("a.xml"), text.into());
    let (fixed, w) = repair(&src);
    assert_eq!(fixed.len(), text.len());
    assert!(!fixed.contains("<?xml"), "{fixed}");
    assert_eq!(
        places(&w),
        [
            "2:1 the `<?xml …?>` declaration comes after a comment, but XML forbids \
          anything before it; the declaration is ignored"
        ]
    );
    assert!(parse(&src, &fixed).is_ok());
}

#[test]
fn a_declaration_that_opens_the_file_and_stylesheets_are_untouched() {
    for text in [
        "<?xml version=\"1.0\"?>\n<world/>",
        "\n<?xml-stylesheet href=\"a\"?><world/>",
        "\n<world/>",
    ] {
        let (fixed, w) = repaired(text);
        assert_eq!(fixed, text);
        assert!(w.is_empty(), "{w:?}");
    }
}
