use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "lunette", version, about = "Label every face of a glasses-frame mesh from a few seeded faces")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Print one JSON line of statistics per mesh (after welding).
    Info {
        #[arg(required = true)]
        meshes: Vec<String>,
    },
}
