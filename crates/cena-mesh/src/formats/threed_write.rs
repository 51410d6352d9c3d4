//! Writer for the native `.3d` layout (NOTES §3): vertex count, strip
//! count, one `x y z nx ny nz s t` line per vertex, one line of indices per
//! strip. A triangle list is written as one three-index strip a triangle.

use std::cell::RefCell;
use std::io::Write;

use super::column_cache::{ColumnCache, Grid, LINE, MAX_PERIOD};
use super::text::{Schedule, format_parallel, push_u32};
use crate::{Mesh, Primitives, Vertex};

/// Vertices a block: enough that handing a block over costs nothing next
/// to formatting it, few enough that the threads share the work evenly.
pub(super) const BLOCK: usize = 16 * 1024;

/// Up to this many vertices a mesh of equal grids has each thread format a
/// run of consecutive blocks ([`Schedule::Runs`]), which keeps the text of
/// all but the first run in memory until its turn (up to ~50 MB of text at
/// this size); larger meshes take blocks as they come.
const RUNS_UP_TO: usize = 1 << 20;

/// The fewest lines a thread's part of a period may have for the parts to
/// be dealt ([`Schedule::Dealt`]): below it a block costs too little next
/// to handing it over, and runs of blocks do better.
const DEALT_PART: usize = 2048;

/// Each group's table has `2 << bits` slots of 24 bytes (192, 192 and
/// 48 KiB: together they stay in a core's cache).
const TABLE_BITS: [u32; 3] = [12, 12, 10];

/// How many lines ahead [`format_vertices`] has the table sets of a line
/// fetched ([`ColumnCache::prefetch`]): one line's formatting is enough
/// time for the memory to answer (1, 2 and 4 were level, 6 % faster than
/// none, one thread, in one process). Only for meshes the writer takes
/// for equal grids (a period found, [`grid_of`]: also any mesh whose
/// texture coordinates are all alike), whose ring streams through the
/// cache and pushes the tables out of it; elsewhere (a sphere, a box) the
/// tables stay in the cache and the fetches were 10 % more instructions
/// for nothing.
const PREFETCH_AHEAD: usize = 2;

/// How many vertices must repeat the first ones' texture coordinates, in
/// order, for the mesh to count as equal grids laid one after the other.
const PERIOD_PROBE: usize = 4;

/// The number of vertices after which the texture coordinates start over,
/// as in a patch set's patches, each a grid with the same (u, v) at the
/// same place: there the same magnitudes often come back (a symmetric
/// model's patches are rotated or mirrored copies), and the writer's ring
/// looks one period back. A guess, never a promise: the ring only ever
/// gives a number's own text, and costs little where it misses (its rows
/// are read in order).
fn grid_period(vs: &[Vertex]) -> Option<usize> {
    let uv = |i: usize| vs[i].uv.map(f32::to_bits);
    let last = MAX_PERIOD.min(vs.len().checked_sub(PERIOD_PROBE)?);
    (1..=last).find(|&p| (0..PERIOD_PROBE).all(|k| uv(p + k) == uv(k)))
}

/// The grids of [`grid_period`] and their rows: a row ends where the
/// second texture coordinate first changes (a patch's grid is laid out a
/// row of `u` at a time), if that divides the period; else the whole
/// period is one row. As much a guess as the period: the ring's mirror
/// only ever gives a number's own text.
pub(super) fn grid_of(vs: &[Vertex]) -> Option<Grid> {
    let period = grid_period(vs)?;
    let v0 = vs[0].uv[1].to_bits();
    let row = (1..period)
        .find(|&i| vs[i].uv[1].to_bits() != v0)
        .filter(|r| period.is_multiple_of(*r))
        .unwrap_or(period);
    Some(Grid { period, row })
}

fn format_vertices(first: usize, vs: &[Vertex], grid: Option<Grid>, out: &mut Vec<u8>) {
    thread_local! {
        // Kept for the thread's next block: a grid's numbers recur.
        static CACHE: RefCell<Option<Box<ColumnCache>>> = const { RefCell::new(None) };
    }
    // The longest line, not an average one: a block that outgrows its
    // buffer copies it whole, and untouched capacity costs no page.
    out.reserve(vs.len() * LINE);
    CACHE.with_borrow_mut(|cache| {
        if cache.as_ref().is_none_or(|c| c.grid() != grid) {
            *cache = Some(Box::new(ColumnCache::new(TABLE_BITS, grid)));
        }
        let Some(cache) = cache else {
            unreachable!("made above")
        };
        cache.start_block();
        let mut line = [0; LINE];
        // The lines whose table sets are fetched ahead: none but a grid's.
        let ahead = if grid.is_some() { vs.len() } else { 0 };
        for (i, v) in vs.iter().enumerate() {
            if i + PREFETCH_AHEAD < ahead {
                let a = &vs[i + PREFETCH_AHEAD];
                let ([x, y, z], [nx, ny, nz]) = (a.position, a.normal);
                cache.prefetch(&[x, y, z, nx, ny, nz]);
            }
            let [x, y, z] = v.position;
            let [nx, ny, nz] = v.normal;
            let [s, t] = v.uv;
            let n = cache.push_line(&mut line, [x, y, z, nx, ny, nz, s, t], first + i);
            out.extend_from_slice(&line[..n]);
        }
    });
}

/// Writes one line per strip. A grid's strips come in runs where each is
/// the one before plus one, index by index (the next column of quads);
/// such a line is the line before with each number counted up by one in
/// its text, which costs a few instructions a number where writing it
/// afresh cost ~30 (`itoap`). Where a number would grow a digit (`99` to
/// `100`) the line is written afresh.
fn format_strips(strips: &[Vec<u32>], out: &mut Vec<u8>) {
    // Where each number of the last line written afresh ends, from the
    // line's start: the lines counted up from it keep its layout.
    let mut ends: Vec<usize> = Vec::new();
    let mut last: Option<(&[u32], usize)> = None;
    for s in strips {
        let start = out.len();
        let follows = last.is_some_and(|(before, _)| {
            before.len() == s.len()
                && !s.is_empty()
                && s.iter()
                    .zip(before)
                    .all(|(i, b)| b.checked_add(1) == Some(*i))
        });
        let counted = match last {
            Some((_, from)) if follows => count_up(out, from, &ends),
            _ => false,
        };
        if !counted {
            ends.clear();
            for (k, &i) in s.iter().enumerate() {
                if k > 0 {
                    out.push(b' ');
                }
                push_u32(out, i);
                ends.push(out.len() - start);
            }
            out.push(b'\n');
        }
        last = Some((s, start));
    }
}

/// Appends a copy of the line that starts at `from` (the last in `out`)
/// with each number one more, its numbers ending at `ends` from the line's
/// start. Where a number would need another digit, appends nothing and
/// says so.
fn count_up(out: &mut Vec<u8>, from: usize, ends: &[usize]) -> bool {
    let start = out.len();
    out.extend_from_within(from..start);
    let line = &mut out[start..];
    let mut begin = 0;
    for &end in ends {
        let mut q = end;
        loop {
            if q == begin {
                // Every digit was a 9: the number grows.
                out.truncate(start);
                return false;
            }
            q -= 1;
            if line[q] == b'9' {
                line[q] = b'0';
            } else {
                line[q] += 1;
                break;
            }
        }
        begin = end + 1;
    }
    true
}

/// The most bytes [`write_3d`] can write for `mesh`: the longest line for
/// every vertex, and every index with as many digits as the largest one.
pub(crate) fn text_bound(mesh: &Mesh) -> u64 {
    let (strips, indices) = match &mesh.primitives {
        Primitives::Strips(s) => (s.len(), s.iter().map(Vec::len).sum()),
        Primitives::Triangles(t) => (t.len() / 3, t.len()),
    };
    counts_text_bound(mesh.vertices.len(), strips, indices)
}

/// [`text_bound`] from the counts alone: `vertices` lines of at most
/// `LINE` bytes, `indices` numbers as long as the largest index, and the
/// header and line ends.
pub(super) fn counts_text_bound(vertices: usize, strips: usize, indices: usize) -> u64 {
    let digits = |n: usize| u64::from(n.checked_ilog10().unwrap_or(0) + 1);
    let header = digits(vertices) + digits(strips) + 2;
    let index = digits(vertices.saturating_sub(1)) + 1;
    header + (vertices * LINE) as u64 + indices as u64 * index + strips as u64
}

/// Writes `mesh` as native `.3d` text.
pub fn write_3d<W: Write>(mesh: &Mesh, w: &mut W) -> std::io::Result<()> {
    let triangles: Vec<Vec<u32>>;
    let strips = match &mesh.primitives {
        Primitives::Strips(s) => s,
        Primitives::Triangles(t) => {
            triangles = t.chunks_exact(3).map(<[u32]>::to_vec).collect();
            &triangles
        }
    };
    writeln!(w, "{}\n{}", mesh.vertices.len(), strips.len())?;
    let indices: usize = strips.iter().map(Vec::len).sum();
    let per_block = (BLOCK * strips.len() / indices.max(1)).max(1);
    let grid = grid_of(&mesh.vertices);
    let period = grid.map(|g| g.period);
    let (vertex_parts, schedule) = vertex_blocks(&mesh.vertices, period);
    // One run over both sections, so a thread done with the last vertex
    // block starts on the strips instead of waiting for the other's.
    let parts: Vec<Part<'_>> = vertex_parts
        .into_iter()
        .chain(strips.chunks(per_block).map(Part::Strips))
        .collect();
    format_parts(&parts, schedule, grid, w)
}

/// Formats `parts` on all threads under `schedule` and writes them in order.
pub(super) fn format_parts<W: Write>(
    parts: &[Part<'_>],
    schedule: Schedule,
    grid: Option<Grid>,
    w: &mut W,
) -> std::io::Result<()> {
    format_parallel(
        parts,
        1,
        schedule,
        |parts, out| {
            for part in parts {
                match *part {
                    Part::Vertices(first, vs) => format_vertices(first, vs, grid, out),
                    Part::Strips(ss) => format_strips(ss, out),
                }
            }
        },
        |b| w.write_all(b),
    )
}

/// The vertex lines' blocks, and how the threads share them out: a
/// period long enough is cut into one part a thread and dealt, so each
/// thread's ring follows its own part of every grid
/// ([`Schedule::Dealt`]); a shorter one has each thread take a run of
/// blocks ([`Schedule::Runs`]); no period, blocks as they come.
pub(super) fn vertex_blocks(vs: &[Vertex], period: Option<usize>) -> (Vec<Part<'_>>, Schedule) {
    let threads = crate::threads::count().min(crate::threads::MOST);
    let blocks = || -> Vec<Part<'_>> {
        (vs.chunks(BLOCK).enumerate())
            .map(|(b, chunk)| Part::Vertices(b * BLOCK, chunk))
            .collect()
    };
    match period {
        Some(p) if threads > 1 && p / threads >= DEALT_PART => {
            // Part `j` ends a `threads`-th of a period after part `j - 1`.
            let cut = |j: usize| (j / threads * p + p * (j % threads) / threads).min(vs.len());
            let parts: Vec<Part<'_>> = (1..)
                .map(|j| (cut(j - 1), cut(j)))
                .take_while(|&(a, _)| a < vs.len())
                .map(|(a, b)| Part::Vertices(a, &vs[a..b]))
                .collect();
            let over = parts.len();
            (parts, Schedule::Dealt { over })
        }
        Some(_) if vs.len() <= RUNS_UP_TO => {
            let over = vs.len().div_ceil(BLOCK);
            (blocks(), Schedule::Runs { over })
        }
        _ => (blocks(), Schedule::Next),
    }
}

/// A block of the file's text: vertex lines (with the index of the first)
/// or strip lines.
pub(super) enum Part<'a> {
    Vertices(usize, &'a [Vertex]),
    Strips(&'a [Vec<u32>]),
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(mesh: &Mesh) -> u64 {
        let mut out = Vec::new();
        write_3d(mesh, &mut out).expect("writing to memory");
        out.len() as u64
    }

    #[test]
    fn the_bound_holds_the_longest_text_and_is_close_to_it() {
        // The longest number with a sign in every column: each line is as
        // long as a line can be.
        let worst = -longest_magnitude();
        let v = Vertex::new([worst; 3], [worst; 3], [worst; 2]);
        let n = 25_000;
        let last = n as u32 - 1;
        let mesh = Mesh {
            vertices: vec![v; n],
            primitives: Primitives::Strips(vec![vec![last; 10]; 7]),
        };
        let (bound, actual) = (text_bound(&mesh), text(&mesh));
        assert!(bound >= actual, "bound {bound} < text {actual}");
        // Only the lines' slack (`LINE` keeps a byte a number to spare)
        // and the header's: the bound is close.
        let slack = (n * (LINE - 8 * 17)) as u64 + 8;
        assert!(bound - actual <= slack, "bound {bound}, text {actual}");
        let list = Mesh {
            primitives: Primitives::Triangles(vec![last; 30]),
            ..mesh
        };
        assert!(text_bound(&list) >= text(&list));
    }

    /// The first number above 10⁻⁶ whose text is as long as a magnitude's
    /// gets (`0.`, five zeros, eight digits: 15 bytes; `LINE` allows 16).
    fn longest_magnitude() -> f32 {
        let mut b = ryu::Buffer::new();
        (1e-6_f32.to_bits()..)
            .map(f32::from_bits)
            .find(|&v| b.format(v).len() == 15)
            .expect("eight-digit numbers are common")
    }

    #[test]
    fn a_patch_sets_grids_and_their_rows_are_found_and_other_meshes_have_none() {
        let set = crate::patch::PatchSet {
            patches: vec![std::array::from_fn(|i| i as u32); 3],
            points: (0..16)
                .map(|i| [f64::from(i % 4), f64::from(i / 4), f64::from((i * 7) % 5)])
                .collect(),
        };
        let mesh = crate::patch::tessellate(&set, 5);
        assert_eq!(grid_of(&mesh.vertices), Some(Grid { period: 36, row: 6 }));
        let sphere = crate::primitives::sphere(1.0, 8, 8);
        assert_eq!(grid_of(&sphere.vertices), None);
        // A period whose first change of `v` does not divide it: one row.
        let uv = [[0.0, 0.0], [0.5, 0.0], [0.0, 0.5], [0.5, 0.5], [1.0, 0.5]];
        let vs: Vec<Vertex> = (0..15)
            .map(|i| Vertex::new([i as f32; 3], [0.0, 0.0, 1.0], uv[i % 5]))
            .collect();
        assert_eq!(grid_of(&vs), Some(Grid { period: 5, row: 5 }));
    }

    #[test]
    fn strips_counted_up_from_the_line_before_read_as_written_afresh() {
        let plain = |strips: &[Vec<u32>]| -> String {
            strips
                .iter()
                .map(|s| {
                    let words: Vec<String> = s.iter().map(u32::to_string).collect();
                    words.join(" ") + "\n"
                })
                .collect()
        };
        let up = |s: &[u32], by: u32| -> Vec<u32> { s.iter().map(|i| i + by).collect() };
        let growing = vec![7, 8, 98, 99, 998, 4_294_967_292];
        let carrying = vec![7, 18, 129, 1_299, 4_294_967_288];
        let mut cases = vec![
            // Numbers that grow a digit (9, 99, 999 to their next) in every
            // step but the first, up to `u32::MAX`.
            (0..4).map(|k| up(&growing, k)).collect::<Vec<_>>(),
            // Two lines counted up through carries of one and two digits
            // (129 to 130, 1299 to 1300, 19 to 20), then 9 to 10.
            (0..4).map(|k| up(&carrying, k)).collect(),
            // Not a run: the same line, a line one less, one of another
            // length, an empty one, then a run again.
            vec![
                vec![5, 6],
                vec![5, 6],
                vec![4, 5],
                vec![5, 6, 7],
                vec![],
                vec![1, 2],
                vec![2, 3],
            ],
        ];
        // A grid's strips, as the primitives lay them out.
        let Primitives::Strips(grid) = crate::primitives::sphere(1.0, 30, 20).primitives else {
            panic!("a sphere is strips")
        };
        cases.push(grid);
        for strips in cases {
            let mut out = Vec::new();
            format_strips(&strips, &mut out);
            let got = String::from_utf8(out).expect("digits");
            assert_eq!(got, plain(&strips), "strips {strips:?}");
        }
    }

    #[test]
    fn a_line_is_counted_up_in_place_unless_a_number_grows() {
        let line = |text: &str| -> (Vec<u8>, Vec<usize>) {
            let ends = text
                .char_indices()
                .filter(|(_, c)| *c == ' ' || *c == '\n')
                .map(|(i, _)| i)
                .collect();
            (text.as_bytes().to_vec(), ends)
        };
        let (mut out, ends) = line("7 18 129 1299\n");
        assert!(count_up(&mut out, 0, &ends));
        assert_eq!(out, b"7 18 129 1299\n8 19 130 1300\n");
        let (mut out, ends) = line("5 99\n");
        assert!(!count_up(&mut out, 0, &ends), "99 grows a digit");
        assert_eq!(out, b"5 99\n", "nothing appended");
    }

    #[test]
    fn the_bound_holds_for_small_and_empty_meshes() {
        for mesh in [
            Mesh::new_strips(),
            Mesh {
                vertices: vec![Vertex::default()],
                primitives: Primitives::Strips(vec![vec![], vec![0]]),
            },
        ] {
            assert!(text_bound(&mesh) >= text(&mesh));
        }
    }
}
