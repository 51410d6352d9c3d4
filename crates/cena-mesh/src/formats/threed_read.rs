//! Reader for every `.3d` layout cena has met (NOTES §3). It looks at the
//! first lines to decide which layout the file has, reads it strictly, and
//! says which one it found, or at which line:col the file stops fitting.
//! Counts are checked against the file's size before anything is allocated,
//! so a hostile count cannot exhaust memory.

use std::path::Path;

use super::scan::Scanner;
use crate::normals::{compute_smooth_normals, flat_from_positions};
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
    /// A count line, then `x y z` lines, three a triangle.
    CountedSoup,
}

impl std::fmt::Display for ThreeDLayout {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ThreeDLayout::Native => "native strips (N, S, x y z nx ny nz s t, strips)",
            ThreeDLayout::IndexedTriangles => "indexed triangles (P, I, x y z lines, indices)",
            ThreeDLayout::TriangleSoup => "triangle soup (x y z lines, three a triangle)",
            ThreeDLayout::CountedSoup => "counted triangle soup (count, x y z lines)",
        })
    }
}

/// Reads `.3d` bytes; `path` is for messages.
pub fn read_3d(path: &Path, bytes: &[u8]) -> Result<(Mesh, ThreeDLayout), MeshError> {
    let mut s = Scanner::new(path, bytes);
    s.skip_blank();
    if s.at_end() {
        return Err(MeshError::invalid(
            path,
            "the file is empty; expected a .3d model",
        ));
    }
    let first = s.count_tokens();
    let second = s.count_tokens_next_line();
    match (first, second) {
        (3, _) => Ok((soup(&mut s, None)?, ThreeDLayout::TriangleSoup)),
        (1, 3) => {
            let n = s.uint("the number of points")?;
            s.end_line("the number of points")?;
            Ok((soup(&mut s, Some(n))?, ThreeDLayout::CountedSoup))
        }
        (1, 1) => two_counts(&mut s),
        (1, 0) => two_counts(&mut s),
        _ => Err(s.error(format!(
            "expected a vertex count or 'x y z' on the first line, found {first} values"
        ))),
    }
}

/// Native and indexed layouts both start with two counts; the third line
/// (8 or 3 values) tells them apart.
fn two_counts(s: &mut Scanner) -> Result<(Mesh, ThreeDLayout), MeshError> {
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
        Ok((native(s, n, m)?, ThreeDLayout::Native))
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

fn native(s: &mut Scanner, n: u64, strips: u64) -> Result<Mesh, MeshError> {
    let n = check_count(s, n, 16, "vertices")?;
    let strip_count = check_count(s, strips, 2, "strips")?;
    if n > u32::MAX as usize {
        return Err(MeshError::invalid(
            s.path,
            "more vertices than 32-bit indices can address",
        ));
    }
    const NAMES: [&str; 8] = ["x", "y", "z", "nx", "ny", "nz", "s", "t"];
    let mut vertices = Vec::with_capacity(n);
    for _ in 0..n {
        s.skip_blank();
        let mut v = [0.0f32; 8];
        for (k, slot) in v.iter_mut().enumerate() {
            *slot = s.f32(NAMES[k])?;
        }
        s.end_line("the 8 values of a vertex")?;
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
    let p = [s.f32("x")?, s.f32("y")?, s.f32("z")?];
    s.end_line("x y z")?;
    Ok(p)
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

fn soup(s: &mut Scanner, count: Option<u64>) -> Result<Mesh, MeshError> {
    let mut points = Vec::new();
    if let Some(c) = count {
        let c = check_count(s, c, 6, "points")?;
        points.reserve(c);
        for _ in 0..c {
            s.skip_blank();
            points.push(point(s)?);
        }
        finish(s, "the points")?;
    } else {
        loop {
            s.skip_blank();
            if s.at_end() {
                break;
            }
            points.push(point(s)?);
        }
    }
    if points.len() % 3 != 0 {
        return Err(MeshError::invalid(
            s.path,
            format!(
                "{} points is not a whole number of triangles (three points each)",
                points.len()
            ),
        ));
    }
    Ok(flat_from_positions(&points))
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
