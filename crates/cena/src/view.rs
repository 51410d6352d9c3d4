//! `cena view`: the interactive viewer.

pub mod camera;
pub mod hot_reload;
pub mod input_script;
pub mod keymap;

/// Arguments of this subcommand.
#[derive(clap::Args, Debug)]
pub struct Args {}

/// Runs the subcommand.
pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("not implemented yet")
}
