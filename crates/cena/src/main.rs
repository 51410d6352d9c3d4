//! `cena`: one command for generating models, inspecting, rendering and
//! viewing scenes. Each subcommand lives in its own module with an `Args`
//! struct and a `run` function, so the course-form binaries (`generator`,
//! `engine`) can share the same code.

use clap::{Parser, Subcommand};

use cena::{bench, conformance, demo, export, generate, inspect, render_cmd, view, web_cmd};

#[derive(Parser)]
#[command(name = "cena", version, about = "A 3D scene engine and mesh generator")]
struct Cli {
    /// Print more detail (backend choice, timings); repeat for more.
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    verbose: u8,
    /// The most model instances a scene may expand to, through all its
    /// includes (render, view, bench, inspect, export, conformance, demo);
    /// groups may be twice as many. Default 10,000,000.
    #[arg(long, global = true, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    max_instances: Option<u64>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write a model file for a primitive or a Bezier patch (same arguments as `generator`).
    Generate(generate::Args),
    /// Print what a scene file was understood to contain.
    Inspect(inspect::Args),
    /// Render a scene headless to PNG.
    Render(render_cmd::Args),
    /// Render every course test scene in a folder and compare with its screenshot.
    Conformance(conformance::Args),
    /// Open a scene in the interactive viewer.
    View(view::Args),
    /// Show the solar-system demo (a PNG render where there is no display).
    Demo(demo::Args),
    /// Measure frame times of a scene without a window.
    Bench(bench::Args),
    /// Write a whole scene, with its animation, as one glTF 2.0 binary.
    Export(export::Args),
    /// Serve the browser viewer (web/dist) and a scene folder on 127.0.0.1.
    Web(web_cmd::Args),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let headless = match &cli.command {
        Command::View(_) => false,
        Command::Demo(a) => demo::renders_png(a),
        _ => true,
    };
    if headless {
        cena::headless_process();
    }
    cena::logging::init(cli.verbose);
    if let Some(n) = cli.max_instances {
        // Set once for the process, so every load (the viewer's hot reload
        // included) counts against the same budget.
        cena_scene::Limits::set_process_default(cena_scene::Limits::with_max_instances(n));
    }
    let result = match cli.command {
        Command::Generate(a) => generate::run(a),
        Command::Inspect(a) => inspect::run(a),
        Command::Render(a) => render_cmd::run(a),
        Command::Conformance(a) => conformance::run(a),
        Command::View(a) => view::run(a),
        Command::Demo(a) => demo::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Export(a) => export::run(a),
        Command::Web(a) => web_cmd::run(a),
    };
    cena::exit_code(result)
}
