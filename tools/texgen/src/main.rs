//! `cena-texgen OUT_DIR`: paints every texture of cena's demo scenes from
//! seeded noise, so the repository ships imagery that is entirely its own and
//! anyone can regenerate it bit for bit.

mod canvas;
mod catalogue;
mod gas;
mod noise;
mod output;
mod rings;
mod rng;
mod rocky;
mod sheet;
mod stellar;
mod uvgrid;
mod worlds;

use anyhow::{Context, Result};
use clap::Parser;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "cena-texgen",
    about = "Write the procedural textures of cena's demo scenes"
)]
struct Cli {
    /// Folder to write into (created if missing), e.g. scenes/textures.
    out_dir: Option<PathBuf>,
    /// Write only these files (by name, e.g. earth.jpg); repeatable.
    #[arg(long = "only", value_name = "FILE")]
    only: Vec<String>,
    /// Also write a PNG contact sheet of everything written, for review.
    #[arg(long, value_name = "PNG")]
    sheet: Option<PathBuf>,
    /// List the textures and exit.
    #[arg(long)]
    list: bool,
}

fn main() -> std::process::ExitCode {
    match run(Cli::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    let all = catalogue::all();
    if cli.list {
        for t in &all {
            println!("{:<20} {}", t.file, t.what);
        }
        return Ok(());
    }
    let Some(dir) = cli.out_dir else {
        anyhow::bail!(
            "missing OUT_DIR: the folder to write the textures into (try scenes/textures)"
        );
    };
    for name in &cli.only {
        if !all.iter().any(|t| t.file == name) {
            anyhow::bail!("--only {name}: no such texture; `cena-texgen --list` shows them");
        }
    }
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let mut written = Vec::new();
    for t in all
        .iter()
        .filter(|t| cli.only.is_empty() || cli.only.iter().any(|o| o == t.file))
    {
        let path = dir.join(t.file);
        let canvas = (t.paint)();
        output::save(&canvas, &path)?;
        println!("wrote {}", path.display());
        if cli.sheet.is_some() {
            written.push(canvas);
        }
    }
    if let Some(sheet) = cli.sheet {
        output::save(&sheet::contact_sheet(&written), &sheet)?;
        println!("wrote {}", sheet.display());
    }
    Ok(())
}
