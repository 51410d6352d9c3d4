//! `cena generate`: the course `generator`'s command ([`cena_cli::generate`])
//! as a subcommand, its options also given as flags.

use cena_mesh::shape::UvLayout;

pub use cena_cli::generate::{HELP, build_primitive, generate, generate_from_args, summary};

/// Arguments of `cena generate`: the same words as `generator`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Run `generator --help` for every primitive and its parameters.")]
pub struct Args {
    /// Build requests estimated above 50 million vertices.
    #[arg(long)]
    pub force: bool,
    /// The texture layout: `course` (the default, as the course's
    /// reference images show) or `2021` (the 2021 project's: the cone's
    /// base and side as two discs). May also come after the primitive.
    #[arg(long, value_name = "LAYOUT", value_parser = parse_layout)]
    pub uv: Option<UvLayout>,
    /// The primitive, its parameters and the output file, e.g. `sphere 1 10 10 out.3d`.
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        required = true,
        value_name = "PRIMITIVE PARAMS... OUT"
    )]
    pub args: Vec<String>,
}

fn parse_layout(s: &str) -> Result<UvLayout, String> {
    s.parse()
}

/// Runs the subcommand and reports what it wrote.
pub fn run(args: Args) -> anyhow::Result<()> {
    let mut words = args.args;
    if let Some(layout) = args.uv {
        words.extend(["--uv".to_string(), layout.name().to_string()]);
    }
    cena_cli::generate::wake_cores_for(&words);
    let (mesh, out) = generate(&words, args.force)?;
    println!("{}", summary(&out, &mesh));
    Ok(())
}
