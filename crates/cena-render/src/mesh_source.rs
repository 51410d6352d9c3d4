//! Reading a model file into a [`Mesh`]. The one place that knows where
//! meshes come from, so the renderer follows `cena_mesh`'s reader.

use std::path::Path;

use cena_mesh::Mesh;

/// Reads a model file; the error text says what was wrong and where.
pub(crate) fn load_mesh(path: &Path) -> Result<Mesh, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    parse_native(&text)
}

/// The native `.3d` layout: vertex count, strip count, vertices
/// `x y z nx ny nz s t`, then one strip of indices per line.
fn parse_native(text: &str) -> Result<Mesh, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let mut header = |what: &str| -> Result<usize, String> {
        let (n, l) = lines.next().ok_or(format!("missing the {what} line"))?;
        l.trim()
            .parse()
            .map_err(|_| format!("line {}: expected the {what}, found {l:?}", n + 1))
    };
    let nv = header("vertex count")?;
    let ns = header("strip count")?;
    let mut mesh = Mesh::new_strips();
    for _ in 0..nv {
        let (n, l) = lines
            .next()
            .ok_or("fewer vertex lines than the count says")?;
        let f: Vec<f32> = l
            .split_ascii_whitespace()
            .map(|w| w.parse::<f32>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("line {}: expected 8 numbers, found {l:?}", n + 1))?;
        if f.len() != 8 {
            return Err(format!(
                "line {}: expected 8 numbers, found {}",
                n + 1,
                f.len()
            ));
        }
        mesh.vertices.push(cena_mesh::Vertex::new(
            [f[0], f[1], f[2]],
            [f[3], f[4], f[5]],
            [f[6], f[7]],
        ));
    }
    let mut strips = Vec::with_capacity(ns);
    for _ in 0..ns {
        let (n, l) = lines
            .next()
            .ok_or("fewer strip lines than the count says")?;
        let s: Vec<u32> = l
            .split_ascii_whitespace()
            .map(|w| w.parse::<u32>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("line {}: expected vertex indices", n + 1))?;
        if let Some(&bad) = s.iter().find(|&&i| i as usize >= nv) {
            return Err(format!(
                "line {}: index {bad} out of range (vertices: {nv})",
                n + 1
            ));
        }
        strips.push(s);
    }
    mesh.primitives = cena_mesh::Primitives::Strips(strips);
    Ok(mesh)
}
