//! The `quadshade-harness` command line.

use clap::{Parser, Subcommand};
use quadshade_harness::ops;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "quadshade-harness",
    version,
    about = "Accuracy, cost and pictures of quadshade's shading methods"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Operation counts of every span filler beside the paper's Table 1.
    Ops {
        /// Span length in pixels.
        #[arg(long, default_value_t = 16)]
        n: usize,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: Result<(), String> = match cli.command {
        Command::Ops { n, json } => {
            if n == 0 || n > 4096 {
                Err(format!("--n {n}: span length must be 1..=4096"))
            } else {
                let rows = ops::table(n);
                if json {
                    serde_json::to_string_pretty(&rows)
                        .map(|s| println!("{s}"))
                        .map_err(|e| e.to_string())
                } else {
                    print!("{}", ops::render_text(&rows, n));
                    Ok(())
                }
            }
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
