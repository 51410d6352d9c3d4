//! Vertex welding. Generators duplicate vertices on purpose (seams, poles,
//! creases) because UVs or normals differ there; welding by position alone
//! recovers the closed surface for topology checks, and merging exact
//! duplicates shrinks meshes read from formats that never share vertices.

use std::collections::HashMap;

use crate::{Mesh, Primitives, Vertex};

/// Triangles over welded positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Welded {
    /// One position per welded vertex: the first of each group met, in
    /// mesh order.
    pub positions: Vec<[f32; 3]>,
    /// The mesh's triangles as indices into `positions`, winding kept;
    /// those that collapsed to a line or a point are dropped.
    pub triangles: Vec<[u32; 3]>,
}

fn cell(p: [f32; 3], tolerance: f32) -> [i64; 3] {
    if tolerance > 0.0 {
        p.map(|c| (f64::from(c) / f64::from(tolerance)).floor() as i64)
    } else {
        // Bit patterns, with -0.0 folded onto +0.0.
        p.map(|c| i64::from((c + 0.0).to_bits()))
    }
}

fn close(a: [f32; 3], b: [f32; 3], tolerance: f32) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= tolerance)
}

/// Welds vertices whose positions lie within `tolerance` on every axis (0:
/// bit-identical) and drops triangles that collapse. Positions that fall
/// into neighbouring grid cells are still found.
pub fn weld_by_position(mesh: &Mesh, tolerance: f32) -> Welded {
    let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let mut remap = Vec::with_capacity(mesh.vertices.len());
    for v in &mesh.vertices {
        let p = v.position;
        let c = cell(p, tolerance);
        let mut found = None;
        let span: &[i64] = if tolerance > 0.0 { &[-1, 0, 1] } else { &[0] };
        'search: for &dx in span {
            for &dy in span {
                for &dz in span {
                    let k = [c[0] + dx, c[1] + dy, c[2] + dz];
                    let hit = cells.get(&k).and_then(|list| {
                        list.iter()
                            .find(|&&i| close(positions[i as usize], p, tolerance))
                    });
                    if let Some(&i) = hit {
                        found = Some(i);
                        break 'search;
                    }
                }
            }
        }
        let id = found.unwrap_or_else(|| {
            let id = positions.len() as u32;
            positions.push(p);
            cells.entry(c).or_default().push(id);
            id
        });
        remap.push(id);
    }
    let triangles = mesh
        .triangles()
        .into_iter()
        .map(|t| t.map(|i| remap[i as usize]))
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    Welded {
        positions,
        triangles,
    }
}

/// What keeps a triangle set from being a closed, consistently oriented
/// surface. All zero means watertight.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct EdgeReport {
    /// Edges used by one triangle only (holes).
    pub boundary: usize,
    /// Edges used by more than two triangles.
    pub non_manifold: usize,
    /// Edges whose two triangles run them in the same direction (a flipped
    /// neighbour).
    pub inconsistent: usize,
}

impl EdgeReport {
    /// No holes, no edge shared by more than two triangles and no flipped
    /// neighbour: a closed, consistently oriented surface.
    pub fn is_watertight(&self) -> bool {
        *self == Self::default()
    }
}

/// Counts edge defects of welded triangles.
pub fn edge_report(triangles: &[[u32; 3]]) -> EdgeReport {
    // Per undirected edge: (uses in a→b order with a<b, uses in b→a order).
    let mut edges: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = edges.entry((a.min(b), a.max(b))).or_default();
            if a < b { e.0 += 1 } else { e.1 += 1 }
        }
    }
    let mut r = EdgeReport::default();
    for &(f, b) in edges.values() {
        match f + b {
            1 => r.boundary += 1,
            2 if f != 1 => r.inconsistent += 1,
            2 => {}
            _ => r.non_manifold += 1,
        }
    }
    r
}

/// Merges vertices that are identical in position, normal and UV (bit for
/// bit), keeping first occurrences in order, and rewrites the indices.
pub fn merge_duplicates(mesh: &mut Mesh) {
    let mut seen: HashMap<[u32; 8], u32> = HashMap::with_capacity(mesh.vertices.len());
    let mut out: Vec<Vertex> = Vec::with_capacity(mesh.vertices.len());
    let remap: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|v| {
            let key: [u32; 8] = bytemuck::cast(*v);
            *seen.entry(key).or_insert_with(|| {
                out.push(*v);
                (out.len() - 1) as u32
            })
        })
        .collect();
    let fix = |i: &mut u32| *i = remap[*i as usize];
    match &mut mesh.primitives {
        Primitives::Strips(s) => s.iter_mut().flatten().for_each(fix),
        Primitives::Triangles(t) => t.iter_mut().for_each(fix),
    }
    mesh.vertices = out;
}
