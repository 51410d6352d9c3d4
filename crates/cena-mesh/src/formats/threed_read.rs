//! Reader for every `.3d` layout cena has met (NOTES §3). It looks at the
//! first lines to decide which layout the file has, reads it strictly, and
//! says which one it found, or at which line:col the file stops fitting.
//! Counts are checked against the file's size before anything is allocated,
//! so a hostile count cannot exhaust memory.

use std::path::Path;

use super::scan::Scanner;
use crate::input::{lone_cr_as_lf, quote, strip_bom};
use crate::normals::{compute_smooth_normals, flat_from_positions, repair_normals};
use crate::{Mesh, MeshError, Primitives, Vertex};

/// The `.3d` layouts the reader understands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThreeDLayout {
    /// `N`, `S`, N lines `x y z nx ny nz s t`, S lines of strip indices.
    Native,
    /// `P`, `I`, P lines `x y z`, then I indices of a triangle list.
    IndexedTriangles,
    /// Only `x y z` lines, three a triangle.
    TriangleSoup,
    /// A count of points, then `x y z` lines, three a triangle.
    CountedSoup,
    /// A count of triangles, then three times as many `x y z` lines.
    CountedTriangles,
    /// Vertex lines with texture coordinates and/or normals, three a
    /// triangle: `width` 5 (`x y z s t`), 6 (`x y z nx ny nz`) or 8
    /// (`x y z nx ny nz s t`), after a count line (of vertices or of
    /// triangles) or not.
    VertexSoup {
        /// Numbers on each vertex line: 5, 6 or 8.
        width: u8,
        /// Whether a count line comes before the vertex lines.
        counted: bool,
    },
}

impl std::fmt::Display for ThreeDLayout {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ThreeDLayout::Native => "native strips (N, S, x y z nx ny nz s t, strips)",
            ThreeDLayout::IndexedTriangles => "indexed triangles (P, I, x y z lines, indices)",
            ThreeDLayout::TriangleSoup => "triangle soup (x y z lines, three a triangle)",
            ThreeDLayout::CountedSoup => "counted triangle soup (point count, x y z lines)",
            ThreeDLayout::CountedTriangles => {
                "counted triangle soup (triangle count, x y z lines, three a triangle)"
            }
            ThreeDLayout::VertexSoup { width, counted } => {
                return write!(
                    f,
                    "triangle soup of '{}' lines{}, three a triangle",
                    line_label(usize::from(*width)),
                    if *counted { " after a count" } else { "" }
                );
            }
        })
    }
}

/// The values of a vertex line of `width` values, by name.
fn names(width: usize) -> &'static [&'static str] {
    match width {
        5 => &["x", "y", "z", "s", "t"],
        6 => &["x", "y", "z", "nx", "ny", "nz"],
        8 => &["x", "y", "z", "nx", "ny", "nz", "s", "t"],
        _ => &["x", "y", "z"],
    }
}

/// A vertex line of `width` values as written: [`names`] joined.
fn line_label(width: usize) -> &'static str {
    match width {
        5 => "x y z s t",
        6 => "x y z nx ny nz",
        8 => "x y z nx ny nz s t",
        _ => "x y z",
    }
}

/// Widths of the vertex lines a soup may have.
const SOUP_WIDTHS: [usize; 4] = [3, 5, 6, 8];

/// What the vertex lines may hold, for messages.
const SOUP_LINES: &str = "'x y z', 'x y z s t', 'x y z nx ny nz' or 'x y z nx ny nz s t'";

/// Reads `.3d` bytes; `path` is for messages. A leading UTF-8 byte-order
/// mark (Windows Notepad writes one) is skipped, and columns count from
/// after it. The layouts that carry normals get their bad normals repaired
/// (see [`repair_normals`]), and non-finite values (`nan`, `inf`,
/// `-1.#IND`, …) are read where they can be repaired: a normal is replaced
/// from its triangles, a texture coordinate read as 0. What was repaired is
/// logged as a warning (one for the normals, one for the texture
/// coordinates); a non-finite position stays an error.
pub fn read_3d(path: &Path, bytes: &[u8]) -> Result<(Mesh, ThreeDLayout), MeshError> {
    let (mesh, layout, warnings) = read_3d_report(path, bytes)?;
    for w in warnings {
        tracing::warn!("{w}");
    }
    Ok((mesh, layout))
}

/// Non-finite values read where they can be repaired, by kind.
#[derive(Default)]
struct NonFinite {
    /// Vertex lines with a non-finite normal value, and the first one.
    normals: usize,
    first_normal: Option<Found>,
    /// Vertex lines with a non-finite texture coordinate, and the first.
    uvs: usize,
    first_uv: Option<Found>,
}

/// Where a value stands and how it is written.
struct Found {
    line: usize,
    col: usize,
    token: String,
}

impl NonFinite {
    /// The warnings for `vertices` vertices read from `path`, the normal
    /// repair's (with the place of the first non-finite normal) included.
    fn warnings(
        &self,
        path: &Path,
        repair: Option<crate::normals::NormalRepair>,
        vertices: usize,
    ) -> Vec<String> {
        let mut out = Vec::new();
        let file = path.display();
        if let Some(m) = repair.and_then(|r| r.message(vertices)) {
            out.push(match &self.first_normal {
                Some(f) => format!(
                    "{file}:{}:{}: {m} (the first not finite, {}, is here)",
                    f.line, f.col, f.token
                ),
                None => format!("{file}: {m}"),
            });
        }
        if let Some(f) = &self.first_uv {
            out.push(format!(
                "{file}:{}:{}: {} of {vertices} texture coordinates were not finite; \
                 read those values as 0 (the first, {}, is here)",
                f.line, f.col, self.uvs, f.token
            ));
        }
        out
    }
}

/// [`read_3d`], returning its warnings instead of logging them.
pub(crate) fn read_3d_report(
    path: &Path,
    bytes: &[u8],
) -> Result<(Mesh, ThreeDLayout, Vec<String>), MeshError> {
    let bytes = lone_cr_as_lf(strip_bom(bytes));
    let mut s = Scanner::new(path, &bytes);
    s.skip_blank();
    if s.at_end() {
        return Err(MeshError::invalid(
            path,
            "the file is empty; expected a .3d model",
        ));
    }
    let first = s.count_tokens();
    let second = s.count_tokens_next_line();
    let mut nf = NonFinite::default();
    let (mut mesh, layout) = match (first, second) {
        (w, _) if SOUP_WIDTHS.contains(&w) => soup(&mut s, w, &mut nf)?,
        (1, w) if SOUP_WIDTHS.contains(&w) => counted(&mut s, w, &mut nf)?,
        (1, 0 | 1) => two_counts(&mut s, &mut nf)?,
        (1, n) => return Err(bad_second_line(&mut s, n)),
        _ => return Err(bad_first_line(&s, first)),
    };
    let has_normals = matches!(layout, ThreeDLayout::VertexSoup { width: 6 | 8, .. });
    let repair = (layout == ThreeDLayout::Native || has_normals).then(|| repair_normals(&mut mesh));
    let warnings = nf.warnings(path, repair, mesh.vertices.len());
    Ok((mesh, layout, warnings))
}

/// The error for a first line that is neither a count nor a vertex line;
/// an OBJ file (`v x y z`) named `.3d` is told so.
fn bad_first_line(s: &Scanner, n: usize) -> MeshError {
    if s.bytes[s.pos..].starts_with(b"v ") || s.bytes[s.pos..].starts_with(b"# ") {
        return s.error(format!(
            "expected a vertex count or {SOUP_LINES} on the first line, found {}: \
             this looks like a Wavefront OBJ file; name it .obj",
            s.found()
        ));
    }
    s.decimal_comma(3).unwrap_or_else(|| {
        s.error(format!(
            "expected a vertex count or {SOUP_LINES} on the first line, found {n} values"
        ))
    })
}

/// The error for a count line followed by a line that is neither a count
/// nor `x y z`, placed on that second line.
fn bad_second_line(s: &mut Scanner, n: usize) -> MeshError {
    if let Err(e) = s
        .uint("the vertex count")
        .and_then(|_| s.end_line("the count"))
    {
        return e;
    }
    s.skip_blank();
    s.decimal_comma(3).unwrap_or_else(|| {
        s.error(format!(
            "expected a second count or {SOUP_LINES} on the line after the first count, found {n} values"
        ))
    })
}

/// Native and indexed layouts both start with two counts; the third line
/// (8 or 3 values) tells them apart.
fn two_counts(s: &mut Scanner, nf: &mut NonFinite) -> Result<(Mesh, ThreeDLayout), MeshError> {
    let n = s.uint("the vertex count")?;
    s.end_line("the vertex count")?;
    s.skip_blank();
    let m = s.uint("the second count (strips, or indices)")?;
    s.end_line("the second count")?;
    s.skip_blank();
    let third = s.count_tokens();
    if third == 3 && n > 0 {
        Ok((indexed(s, n, m)?, ThreeDLayout::IndexedTriangles))
    } else {
        Ok((native(s, n, m, nf)?, ThreeDLayout::Native))
    }
}

/// Refuses a count that cannot fit in the bytes left, each item needing at
/// least `min_bytes`.
fn check_count(s: &Scanner, count: u64, min_bytes: u64, what: &str) -> Result<usize, MeshError> {
    let left = (s.bytes.len() - s.pos) as u64;
    if count.saturating_mul(min_bytes) > left + min_bytes {
        return Err(MeshError::invalid(
            s.path,
            format!(
                "the file says {count} {what}, but only {left} bytes follow (line {})",
                s.line()
            ),
        ));
    }
    usize::try_from(count)
        .map_err(|_| MeshError::invalid(s.path, format!("{count} {what} is too many")))
}

fn native(s: &mut Scanner, n: u64, strips: u64, nf: &mut NonFinite) -> Result<Mesh, MeshError> {
    let n = check_count(s, n, 16, "vertices")?;
    let strip_count = check_count(s, strips, 2, "strips")?;
    if n > u32::MAX as usize {
        return Err(MeshError::invalid(
            s.path,
            "more vertices than 32-bit indices can address",
        ));
    }
    let mut vertices = Vec::with_capacity(n);
    for _ in 0..n {
        s.skip_blank();
        let v = row_as(s, 8, "the 8 values of a vertex", nf)?;
        vertices.push(Vertex::new(
            [v[0], v[1], v[2]],
            [v[3], v[4], v[5]],
            [v[6], v[7]],
        ));
    }
    let mut out = Vec::with_capacity(strip_count);
    for _ in 0..strip_count {
        s.skip_blank();
        if s.at_end() {
            return Err(s.error(format!(
                "the file ends after {} of its {strip_count} strips",
                out.len()
            )));
        }
        let mut strip = Vec::new();
        while !s.at_line_end() {
            strip.push(index(s, n)?);
        }
        s.end_line("a strip")?;
        out.push(strip);
    }
    finish(s, "the strips")?;
    Ok(Mesh {
        vertices,
        primitives: Primitives::Strips(out),
    })
}

fn index(s: &mut Scanner, n: usize) -> Result<u32, MeshError> {
    let i = s.uint("a vertex index")?;
    if i >= n as u64 {
        return Err(s
            .error(format!(
                "vertex index {i} is out of range: the file has {n} vertices"
            ))
            .shift_back(i));
    }
    Ok(i as u32)
}

fn point(s: &mut Scanner) -> Result<[f32; 3], MeshError> {
    let v = row(s, 3, &mut NonFinite::default())?;
    Ok([v[0], v[1], v[2]])
}

/// One vertex line of `width` values ([`names`]), on a line of its own.
fn row(s: &mut Scanner, width: usize, nf: &mut NonFinite) -> Result<[f32; 8], MeshError> {
    row_as(s, width, line_label(width), nf)
}

/// [`row`], saying `what` the values were when the line goes on.
///
/// The position must be finite; every value after it is a normal or a
/// texture coordinate, which may be infinity or NaN in any spelling: a
/// normal is left non-finite for [`repair_normals`], a texture coordinate
/// becomes 0. Each kind is counted once per line in `nf`.
fn row_as(
    s: &mut Scanner,
    width: usize,
    what: &str,
    nf: &mut NonFinite,
) -> Result<[f32; 8], MeshError> {
    let mut read = |s: &mut Scanner| {
        let mut v = [0.0f32; 8];
        let (mut normal, mut uv) = (None, None);
        for (k, (slot, name)) in v.iter_mut().zip(names(width)).enumerate() {
            if k < 3 {
                *slot = s.f32(name)?;
                continue;
            }
            s.skip_spaces();
            let (start, line, col) = (s.pos, s.line(), s.col());
            let value = s.f32_or_non_finite(name)?;
            if value.is_finite() {
                *slot = value;
                continue;
            }
            let found = || Found {
                line,
                col,
                token: quote(&s.bytes[start..s.pos]),
            };
            // Texture coordinates: the last two of 5 and 8 values.
            if width == 5 || k >= 6 {
                *slot = 0.0;
                uv = uv.or_else(|| Some(found()));
            } else {
                *slot = value;
                normal = normal.or_else(|| Some(found()));
            }
        }
        s.end_line(what)?;
        if let Some(f) = normal {
            nf.normals += 1;
            nf.first_normal.get_or_insert(f);
        }
        if let Some(f) = uv {
            nf.uvs += 1;
            nf.first_uv.get_or_insert(f);
        }
        Ok(v)
    };
    read(s).map_err(|e| s.decimal_comma(width).unwrap_or(e))
}

fn indexed(s: &mut Scanner, p: u64, i: u64) -> Result<Mesh, MeshError> {
    let p = check_count(s, p, 6, "points")?;
    let count = check_count(s, i, 2, "indices")?;
    if count % 3 != 0 {
        return Err(MeshError::invalid(
            s.path,
            format!("{count} indices is not a whole number of triangles"),
        ));
    }
    let mut vertices = Vec::with_capacity(p);
    for _ in 0..p {
        s.skip_blank();
        vertices.push(Vertex::new(point(s)?, [0.0; 3], [0.0; 2]));
    }
    let mut idx = Vec::with_capacity(count);
    for _ in 0..count {
        s.skip_blank();
        if s.at_end() {
            return Err(s.error(format!(
                "the file ends after {} of its {count} indices",
                idx.len()
            )));
        }
        idx.push(index(s, p)?);
    }
    finish(s, "the indices")?;
    let mut mesh = Mesh {
        vertices,
        primitives: Primitives::Triangles(idx),
    };
    compute_smooth_normals(&mut mesh);
    Ok(mesh)
}

/// Vertex lines of `width` values to the end of the file, three a triangle.
fn soup(
    s: &mut Scanner,
    width: usize,
    nf: &mut NonFinite,
) -> Result<(Mesh, ThreeDLayout), MeshError> {
    not_decimal_commas(s, width)?;
    let mut rows = Vec::new();
    loop {
        s.skip_blank();
        if s.at_end() {
            break;
        }
        rows.push(row(s, width, nf)?);
    }
    let layout = if width == 3 {
        ThreeDLayout::TriangleSoup
    } else {
        soup_layout(width, false)
    };
    Ok((triangles_of(s, &rows, width)?, layout))
}

/// `x,y z` decimal commas split into more values than the line has: a
/// first vertex line of 3 values written with decimal commas is refused
/// with the hint, not read as 5, 6 or 8 values.
fn not_decimal_commas(s: &Scanner, width: usize) -> Result<(), MeshError> {
    match s.decimal_comma(3) {
        Some(e) if width != 3 => Err(e),
        _ => Ok(()),
    }
}

fn soup_layout(width: usize, counted: bool) -> ThreeDLayout {
    ThreeDLayout::VertexSoup {
        width: width as u8,
        counted,
    }
}

/// A count line, then vertex lines of `width` values. Most files count the
/// points; many count the triangles (three lines each). The point reading
/// wins when the lines fit it; otherwise the lines must number exactly
/// three times the count, so a file never fits both and a broken one fits
/// neither.
fn counted(
    s: &mut Scanner,
    width: usize,
    nf: &mut NonFinite,
) -> Result<(Mesh, ThreeDLayout), MeshError> {
    let at_count = s.clone();
    let n = s.uint("the number of points (or of triangles)")?;
    s.end_line("the number of points")?;
    let c = check_count(s, n, 2 * width as u64, "points")?;
    s.skip_blank();
    not_decimal_commas(s, width)?;
    let mut rows = Vec::with_capacity(c);
    loop {
        s.skip_blank();
        if s.at_end() {
            break;
        }
        if rows.len() == c && s.count_tokens() != width {
            return Err(s.error(format!(
                "unexpected data after the {c} points: {}",
                s.found()
            )));
        }
        rows.push(row(s, width, nf)?);
    }
    let layout = if rows.len() == c {
        ThreeDLayout::CountedSoup
    } else if rows.len() == c.saturating_mul(3) {
        ThreeDLayout::CountedTriangles
    } else {
        return Err(at_count.error(format!(
            "the count says {c}, but {} '{}' lines follow: expected {c} (a count of points) \
             or {} (a count of triangles, three lines each)",
            rows.len(),
            line_label(width),
            c.saturating_mul(3)
        )));
    };
    let layout = if width == 3 {
        layout
    } else {
        soup_layout(width, true)
    };
    Ok((triangles_of(s, &rows, width)?, layout))
}

/// The mesh of a soup of vertex lines, which must hold whole triangles:
/// flat-shaded unless the lines give normals, with their texture
/// coordinates where they give them.
fn triangles_of(s: &Scanner, rows: &[[f32; 8]], width: usize) -> Result<Mesh, MeshError> {
    if !rows.len().is_multiple_of(3) {
        return Err(MeshError::invalid(
            s.path,
            format!(
                "{} points is not a whole number of triangles (three points each)",
                rows.len()
            ),
        ));
    }
    let position = |r: &[f32; 8]| [r[0], r[1], r[2]];
    if width == 6 || width == 8 {
        let uv = |r: &[f32; 8]| if width == 8 { [r[6], r[7]] } else { [0.0; 2] };
        let vertices: Vec<Vertex> = rows
            .iter()
            .map(|r| Vertex::new(position(r), [r[3], r[4], r[5]], uv(r)))
            .collect();
        let count = vertices.len() as u32;
        return Ok(Mesh {
            vertices,
            primitives: Primitives::Triangles((0..count).collect()),
        });
    }
    let points: Vec<[f32; 3]> = rows.iter().map(position).collect();
    let mut mesh = flat_from_positions(&points);
    if width == 5 {
        for (v, r) in mesh.vertices.iter_mut().zip(rows) {
            v.uv = [r[3], r[4]];
        }
    }
    Ok(mesh)
}

fn finish(s: &mut Scanner, after: &str) -> Result<(), MeshError> {
    s.skip_blank();
    if s.at_end() {
        Ok(())
    } else {
        Err(s.error(format!("unexpected data after {after}: {}", s.found())))
    }
}

trait ShiftBack {
    fn shift_back(self, value: u64) -> Self;
}

impl ShiftBack for MeshError {
    /// Moves a column back to the start of the number just read.
    fn shift_back(mut self, value: u64) -> Self {
        if let MeshError::Syntax { col, .. } = &mut self {
            let digits = value.checked_ilog10().unwrap_or(0) as usize + 1;
            *col = col.saturating_sub(digits).max(1);
        }
        self
    }
}

#[cfg(test)]
#[path = "threed_read_tests.rs"]
mod tests;
