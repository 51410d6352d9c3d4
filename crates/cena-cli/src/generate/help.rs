//! The hand-written usage text: the course forms are positional and vary in
//! length, which clap cannot describe, so this says it plainly.

/// What `generator --help` prints.
pub const HELP: &str = "\
generator: write a model file for a primitive or a set of Bezier patches

Usage: generator <primitive> <parameters...> <out> [--force] [--uv course|2021]

Primitives (sizes are numbers > 0; counts are whole numbers):
  plane    LENGTH [DIVISIONS] OUT          square in XZ, centred, facing +Y (DIVISIONS ≥ 1, default 1)
  box      LENGTH DIVISIONS OUT            cube centred at the origin, each face DIVISIONS×DIVISIONS
  box      X Y Z [DIVISIONS] OUT           box with sides X, Y, Z (DIVISIONS ≥ 1, default 1)
  sphere   RADIUS SLICES STACKS OUT        centred (SLICES ≥ 3, STACKS ≥ 2)
  cone     RADIUS HEIGHT SLICES STACKS OUT base on XZ facing −Y, apex at +HEIGHT (SLICES ≥ 3, STACKS ≥ 1)
  cylinder RADIUS HEIGHT SLICES STACKS OUT centred, from −HEIGHT/2 to +HEIGHT/2 (SLICES ≥ 3, STACKS ≥ 1)
  torus    R r SLICES STACKS OUT           about Y; R centre to tube centre, r tube radius < R (both counts ≥ 3)
  ring     RIN ROUT SLICES OUT             flat two-sided annulus in XZ, RIN < ROUT (SLICES ≥ 3)
  patch    FILE.patch TESSELLATION OUT     Bezier patches, TESSELLATION×TESSELLATION quads each (≥ 1)
  bezier   FILE.patch TESSELLATION OUT     the same as patch

The extension of OUT picks the format:
  .3d   cena's native text: vertex count, strip count, \"x y z nx ny nz s t\" lines, strip index lines
  .obj  Wavefront OBJ with normals and texture coordinates
  .ply  binary little-endian PLY
  .glb  glTF 2.0 binary (one mesh, indexed triangles, normals, texture coordinates)

Options (anywhere on the line, before, between or after the words):
  --force       build requests estimated above 50 million vertices
  --uv LAYOUT   the texture layout: course (the default: the course's reference
                images; the cone's side wraps the image, t up the height) or 2021
                (the 2021 project's: the cone's base and side as two discs)
  -h, --help    print this text

Examples:
  generator sphere 1 10 10 sphere_1_10_10.3d
  generator box 2 3 box_2_3.3d
  generator patch teapot.patch 10 bezier_10.3d
  generator torus 1 0.3 64 32 torus.glb
  generator cone 1 2 4 3 cone_1_2_4_3.3d --uv 2021

Exit status: 0 written, 1 a file could not be read or written, 2 bad arguments.
";
