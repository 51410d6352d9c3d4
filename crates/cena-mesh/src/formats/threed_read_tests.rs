//! Tests of the `.3d` reader: every layout users wrote, the counts'
//! checks, non-finite numbers and the errors' places.

use super::*;

fn read(text: &str) -> Result<(Mesh, ThreeDLayout), String> {
    read_3d(Path::new("m.3d"), text.as_bytes()).map_err(|e| e.to_string())
}

const NATIVE: &str = "3\n1\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n";
const SIX_POINTS: &str = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 1\n0 1 1\n";

#[test]
fn a_byte_order_mark_is_skipped_in_every_layout() {
    for text in [
        NATIVE,
        "4\n3\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1 2\n",
        SIX_POINTS,
    ] {
        let with_bom = format!("\u{feff}{text}");
        assert_eq!(read(&with_bom), read(text), "{text:?}");
    }
    // Columns count from after the mark, as in the scene XML reader.
    let bad = format!("\u{feff}{}", NATIVE.replace("1 0 0 0", "1 0 q 0"));
    let e = read(&bad).unwrap_err();
    assert_eq!(e, "m.3d:4:5: expected z (a finite number), found 'q'");
    let e = read("\u{feff}x 0 0\n").unwrap_err();
    assert_eq!(e, "m.3d:1:1: expected x (a finite number), found 'x'");
}

#[test]
fn invisible_characters_in_a_found_token_are_shown_escaped() {
    let e = read(&NATIVE.replacen("0 0 0 0", "\u{feff}0 0 0 0", 1)).unwrap_err();
    assert_eq!(
        e,
        "m.3d:3:1: expected x (a finite number), found '\\u{feff}0'"
    );
    let e = read("0 0 0\n1 \x01 0\n").unwrap_err();
    assert_eq!(e, "m.3d:2:3: expected y (a finite number), found '\\u{1}'");
}

#[test]
fn a_count_of_triangles_is_read_when_the_lines_are_three_times_it() {
    let (m, l) = read(&format!("2\n{SIX_POINTS}")).unwrap();
    assert_eq!(l, ThreeDLayout::CountedTriangles);
    assert_eq!(m.triangle_count(), 2);
    let (m, l) = read("1\n0 0 0\n1 0 0\n0 1 0\n").unwrap();
    assert_eq!((l, m.triangle_count()), (ThreeDLayout::CountedTriangles, 1));
    // A point count that fits wins: 3 then 3 lines is one triangle.
    let (m, l) = read("3\n0 0 0\n1 0 0\n0 1 0\n").unwrap();
    assert_eq!((l, m.triangle_count()), (ThreeDLayout::CountedSoup, 1));
    let (_, l) = read(&format!("6\n{SIX_POINTS}")).unwrap();
    assert_eq!(l, ThreeDLayout::CountedSoup);
}

#[test]
fn a_count_that_fits_neither_reading_is_refused_at_the_count() {
    let e = read("2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 1\n").unwrap_err();
    assert_eq!(
        e,
        "m.3d:1:1: the count says 2, but 5 'x y z' lines follow: expected 2 (a count of \
         points) or 6 (a count of triangles, three lines each)"
    );
    let e = read("2\n0 0 0\n1 0 0\nend\n").unwrap_err();
    assert_eq!(e, "m.3d:4:1: unexpected data after the 2 points: 'end'");
    // Past the count, a broken point line is reported where it is.
    let e = read("2\n0 0 0\n1 0 0\n0 1 0\n0 0 x\n1 0 1\n0 1 1\n").unwrap_err();
    assert_eq!(e, "m.3d:5:5: expected z (a finite number), found 'x'");
    let e = read("4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n").unwrap_err();
    assert!(
        e.contains("4 points is not a whole number of triangles"),
        "{e}"
    );
}

#[test]
fn decimal_commas_are_named_at_the_number() {
    let text = "4\n1\n-1,0 0 1 0 1 0 0 0\n1 0 1 0 1 0 1 0\n-1 0 -1 0 1 0 0 1\n\
                1 0 -1 0 1 0 1 1\n0 1 2 3\n";
    let e = read(text).unwrap_err();
    assert_eq!(
        e,
        "m.3d:3:1: expected a number such as 0.5 (with a dot, not a comma), found '-1,0'"
    );
    let e = read("0 0 0\n1 0 0\n0 1,5 0\n").unwrap_err();
    assert_eq!(
        e,
        "m.3d:3:3: expected a number such as 0.5 (with a dot, not a comma), found '1,5'"
    );
    let e = read("-1,5 0,0 1,0\n1,0 0,0 1,0\n1,0 0,0 -1,0\n").unwrap_err();
    assert!(
        e.starts_with("m.3d:1:1: expected a number such as 0.5"),
        "{e}"
    );
    // Commas that separate values are still read as separators.
    let (m, _) = read("-1,0,1\n1,0,1\n1,0,-1\n").unwrap();
    assert_eq!(m.vertices[2].position, [1.0, 0.0, -1.0]);
}

/// Student layouts with full vertex lines, three a triangle: with or
/// without a count (of vertices or of triangles), 5, 6 or 8 values.
#[test]
fn soups_of_vertex_lines_keep_their_normals_and_texture_coordinates() {
    let tri8 = "0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n";
    for (text, width, counted) in [
        (format!("3\n{tri8}"), 8, true),
        (format!("1\n{tri8}"), 8, true),
        (tri8.to_string(), 8, false),
    ] {
        let (m, l) = read(&text).unwrap();
        assert_eq!(l, ThreeDLayout::VertexSoup { width, counted }, "{text}");
        assert_eq!(m.triangle_count(), 1);
        assert_eq!(m.vertices[1].uv, [1.0, 0.0]);
        assert_eq!(m.vertices[2].normal, [0.0, 0.0, 1.0]);
    }
    // Normals only: kept (a zero one repaired from its triangle).
    let (m, l) = read("3\n0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n").unwrap();
    assert_eq!(
        l,
        ThreeDLayout::VertexSoup {
            width: 6,
            counted: true
        }
    );
    assert_eq!(m.vertices[1].normal, [0.0, 0.0, 1.0]);
    // Texture coordinates only: flat normals from the winding.
    let (m, l) = read("0 0 0 0 0\n0 1 0 0 1\n1 0 0 1 0\n").unwrap();
    assert_eq!(
        l,
        ThreeDLayout::VertexSoup {
            width: 5,
            counted: false
        }
    );
    assert_eq!(m.vertices[0].normal, [0.0, 0.0, -1.0]);
    assert_eq!(m.vertices[2].uv, [1.0, 0.0]);
    // A line of another width is placed.
    let e = read("3\n0 0 0 0 0 1\n1 0 0 0 0\n0 1 0 0 0 1\n").unwrap_err();
    assert!(e.starts_with("m.3d:3:"), "{e}");
    assert!(e.contains("nz"), "{e}");
    assert_eq!(
        ThreeDLayout::VertexSoup {
            width: 6,
            counted: true
        }
        .to_string(),
        "triangle soup of 'x y z nx ny nz' lines after a count, three a triangle"
    );
}

#[test]
fn lone_cr_line_ends_read_as_line_ends() {
    let (m, l) = read("3\r0 0 0\r1 0 0\r0 1 0\r").unwrap();
    assert_eq!((l, m.triangle_count()), (ThreeDLayout::CountedSoup, 1));
    let e = read("3\r0 0 0\r1 0\r0 1 0\r").unwrap_err();
    assert!(e.starts_with("m.3d:3:"), "{e}");
}

#[test]
fn lines_that_fit_no_layout_list_the_ones_that_do() {
    let e = read("3\n0 0 0 1\n1 0 0 1\n0 1 0 1\n").unwrap_err();
    assert!(
        e.ends_with(
            "expected a second count or 'x y z', 'x y z s t', 'x y z nx ny nz' or \
             'x y z nx ny nz s t' on the line after the first count, found 4 values"
        ),
        "{e}"
    );
    let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap_err();
    assert!(e.starts_with("m.3d:1:1: "), "{e}");
    assert!(e.contains("Wavefront OBJ file; name it .obj"), "{e}");
}

#[test]
fn zero_and_unscaled_normals_are_repaired_on_load() {
    let text = "4\n1\n0 0 0 0 0 0 0 0\n1 0 0 0 0 2 1 0\n0 1 0 0 0 1 0 1\n0 0 -1 0 1 0 0 0\n0 1 2\n";
    let (m, _) = read(text).unwrap();
    let n: Vec<[f32; 3]> = m.vertices.iter().map(|v| v.normal).collect();
    // Replaced from its triangle, rescaled, kept, and (unused) +Y.
    assert_eq!(
        n,
        vec![[0.0, 0.0, 1.0]; 3]
            .into_iter()
            .chain([[0.0, 1.0, 0.0]])
            .collect::<Vec<_>>()
    );
}

#[test]
fn models_without_triangles_load_and_say_so() {
    for text in [
        "0\n0\n",
        "3\n0\n0 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0\n0 0 1 0 1 0 0 0\n",
        "3\n2\n0 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0\n0 0 1 0 1 0 0 0\n0 1\n2\n",
    ] {
        let (m, l) = read(text).unwrap();
        assert_eq!(l, ThreeDLayout::Native);
        assert!(!m.has_triangles(), "{text:?}");
        assert_eq!(m.triangle_count(), 0);
    }
}

fn report(text: &str) -> Result<(Mesh, ThreeDLayout, Vec<String>), String> {
    read_3d_report(Path::new("m.3d"), text.as_bytes()).map_err(|e| e.to_string())
}

/// The spellings of infinity and NaN that C libraries, MSVC, Java and
/// .NET print, as they reach a `.3d` file through `printf` or `<<`.
const SPELLINGS: [&str; 24] = [
    "inf",
    "-inf",
    "INF",
    "Infinity",
    "-Infinity",
    "nan",
    "-nan",
    "NaN",
    "NAN",
    "nan(ind)",
    "-nan(ind)",
    "1.#INF",
    "-1.#INF",
    "1.#IND",
    "-1.#IND",
    "1.#QNAN",
    "-1.#QNAN",
    "1.#INF00",
    "-1.#IND00",
    "1.#SNAN",
    "1.#J",
    "nanq",
    "∞",
    "1e39",
];

#[test]
fn non_finite_normals_and_texture_coordinates_are_repaired_with_one_warning_each() {
    let text = "3\n1\n0 0 0 nan 0 1 0 0\n1 0 0 0 0 1 1.#QNAN 0\n\
                0 1 0 -1.#IND inf 1 0 -nan(ind)\n0 1 2\n";
    let (m, layout, w) = report(text).unwrap();
    assert_eq!(layout, ThreeDLayout::Native);
    for v in &m.vertices {
        assert_eq!(v.normal, [0.0, 0.0, 1.0], "{v:?}");
    }
    let uv: Vec<[f32; 2]> = m.vertices.iter().map(|v| v.uv).collect();
    assert_eq!(uv, [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]);
    assert_eq!(
        w,
        [
            "m.3d:3:7: 2 of 3 vertex normals were not finite; replaced them with the \
             normals of their triangles (the first not finite, 'nan', is here)",
            "m.3d:4:13: 2 of 3 texture coordinates were not finite; read those values as 0 \
             (the first, '1.#QNAN', is here)",
        ]
    );
    // What is finite on a line keeps its value.
    let (m, _, _) =
        report("3\n1\n0 0 0 0 0 1 0.5 nan\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n").unwrap();
    assert_eq!(m.vertices[0].uv, [0.5, 0.0]);
}

#[test]
fn every_spelling_is_read_in_a_normal_and_a_texture_coordinate() {
    for t in SPELLINGS {
        let text = format!("3\n1\n0 0 0 {t} 0 1 0 0\n1 0 0 0 0 1 {t} 0\n0 1 0 0 0 1 0 1\n0 1 2\n");
        let (m, _, w) = report(&text).unwrap_or_else(|e| panic!("{t}: {e}"));
        assert_eq!(m.vertices[0].normal, [0.0, 0.0, 1.0], "{t}");
        assert_eq!(m.vertices[1].uv, [0.0, 0.0], "{t}");
        assert_eq!(w.len(), 2, "{t}: {w:#?}");
        assert!(
            w[0].starts_with("m.3d:3:7: 1 of 3 vertex normals were not finite"),
            "{t}: {w:#?}"
        );
        assert!(
            w[1].starts_with("m.3d:4:13: 1 of 3 texture coordinates"),
            "{t}: {w:#?}"
        );
    }
}

#[test]
fn a_non_finite_position_stays_an_error_in_every_layout() {
    for t in SPELLINGS {
        for (text, at, name) in [
            (
                format!("3\n1\n0 {t} 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n0 1 2\n"),
                "3:3",
                "y",
            ),
            (
                format!("0 0 0 0 0 1\n1 0 {t} 0 0 1\n0 1 0 0 0 1\n"),
                "2:5",
                "z",
            ),
            (
                format!("3\n0 0 0 0 0\n{t} 0 0 1 0\n0 1 0 0 1\n"),
                "3:1",
                "x",
            ),
            (format!("3\n3\n0 0 0\n1 0 0\n0 {t} 0\n0 1 2\n"), "5:3", "y"),
            (format!("0 0 0\n1 0 0\n0 1 {t}\n"), "3:5", "z"),
        ] {
            let e = report(&text).map(|_| ()).unwrap_err();
            let want = format!("m.3d:{at}: expected {name} (a finite number), found '{t}'");
            assert_eq!(e, want, "{text:?}");
        }
    }
}

#[test]
fn soups_with_normals_or_texture_coordinates_are_repaired_too() {
    let tri8 = "0 0 0 NaN 0 1 0 0\n1 0 0 0 0 1 1 1.#IND\n0 1 0 0 0 1 0 1\n";
    let tri6 = "0 0 0 0 0 1\n1 0 0 -Infinity 0 0\n0 1 0 0 0 1\n";
    let tri5 = "0 0 0 inf 0\n1 0 0 1 0\n0 1 0 0 -1.#IND\n";
    for (text, line, normals, uvs) in [
        (tri8.to_string(), 1, true, true),
        (format!("3\n{tri8}"), 2, true, true),
        (format!("1\n{tri8}"), 2, true, true),
        (tri6.to_string(), 1, true, false),
        (format!("3\n{tri6}"), 2, true, false),
        (tri5.to_string(), 1, false, true),
        (format!("1\n{tri5}"), 2, false, true),
    ] {
        let (m, layout, w) = report(&text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(
            matches!(layout, ThreeDLayout::VertexSoup { .. }),
            "{layout}"
        );
        for v in &m.vertices {
            assert!(v.normal.iter().chain(&v.uv).all(|c| c.is_finite()), "{v:?}");
            assert_eq!(v.normal, [0.0, 0.0, 1.0], "{text:?}: {v:?}");
        }
        let want = usize::from(normals) + usize::from(uvs);
        assert_eq!(w.len(), want, "{text:?}: {w:#?}");
        if normals {
            let at = if text.contains("-Infinity") {
                line + 1
            } else {
                line
            };
            assert!(w[0].starts_with(&format!("m.3d:{at}:")), "{w:#?}");
            assert!(
                w[0].contains("1 of 3 vertex normals were not finite"),
                "{w:#?}"
            );
        }
        if uvs {
            assert!(
                w[want - 1].contains("texture coordinates were not finite"),
                "{w:#?}"
            );
        }
    }
}

#[test]
fn zero_and_non_finite_normals_share_one_warning() {
    let text = "3\n1\n0 0 0 0 0 0 0 0\n1 0 0 nan nan nan 1 0\n0 1 0 0 0 2 0 1\n0 1 2\n";
    let (_, _, w) = report(text).unwrap();
    assert_eq!(
        w,
        [
            "m.3d:4:7: 2 of 3 vertex normals were zero or not finite (1 not finite); \
             replaced them with the normals of their triangles; 1 of 3 vertex normals \
             were not unit length; normalised them (the first not finite, 'nan', is here)"
        ]
    );
    // Without a non-finite value, the warning is the one it always was.
    let (_, _, w) = report(&text.replace("nan nan nan", "0 0 1")).unwrap();
    assert_eq!(
        w,
        [
            "m.3d: 1 of 3 vertex normals were zero or not finite; replaced them with the \
             normals of their triangles; 1 of 3 vertex normals were not unit length; \
             normalised them"
        ]
    );
}
