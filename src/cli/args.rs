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
    /// Print the k smallest eigenvalues of L x = λ M x, ascending, one per line.
    Spectrum {
        mesh: String,
        #[arg(long, default_value_t = 50)]
        k: usize,
        /// Write the eigenvalues here instead of stdout.
        #[arg(long)]
        out: Option<String>,
        /// Write the eigenvectors here: one line per welded vertex, k columns.
        #[arg(long)]
        vectors: Option<String>,
        /// Print stage times (read, build, factorise, iterate) as JSON on stderr.
        #[arg(long)]
        timings: bool,
        /// Also write L (PREFIX.L.mtx, Matrix Market) and the lumped mass (PREFIX.M.txt).
        #[arg(long, value_name = "PREFIX")]
        matrices: Option<String>,
    },
    /// Midpoint-subdivide a mesh (each triangle into four), TIMES times; writes OFF.
    Subdivide {
        mesh: String,
        #[arg(long, default_value_t = 1)]
        times: usize,
        #[arg(long)]
        out: String,
    },
}
