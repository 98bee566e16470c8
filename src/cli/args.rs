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
    /// Label every face of MESH from seeded faces; writes one label per input face.
    Segment {
        mesh: String,
        /// Seeds JSON: {"labels": [...], "seeds": [{"face": F, "label": L}]}.
        #[arg(long)]
        seeds: String,
        /// default, crease-walk, report or random-walk.
        #[arg(long, default_value = "default")]
        method: String,
        #[arg(long)]
        out: String,
        #[arg(long)]
        timings: bool,
    },
    /// Generate a glasses frame (two rims, a bridge, two tenons) with its true labels; with
    /// --pieces, a metal frame in separate pieces, as try-on assets come.
    Generate {
        /// Grid cells across the frame; faces grow as about 0.7·N².
        #[arg(long, default_value_t = 120)]
        resolution: usize,
        #[arg(long)]
        temples: bool,
        /// A frame in pieces of this design (aviator, round, rimless, browline), written as
        /// GLB with one named node per piece; its labels are the classes of real-frames/
        /// (0 temple, 1 front, 2 lens, 3 nose pad, 4 hardware). --resolution is ignored.
        #[arg(long)]
        pieces: Option<String>,
        /// With --pieces: proportions drawn from this seed (lenses, bridge, wire), as frames of
        /// one design differ between makers; 0 keeps the design's own.
        #[arg(long, default_value_t = 0)]
        variant: u64,
        #[arg(long)]
        out: String,
        #[arg(long)]
        labels_out: Option<String>,
    },
    /// Label TARGET from labelled (or seeded) templates: each --source followed by its
    /// --source-labels or --source-seeds; several templates are fused per face.
    Transfer {
        /// A template mesh (repeat for several templates).
        #[arg(long = "source")]
        sources: Vec<String>,
        /// A template set (`lunette train`, or the page's "Export library"): each of its
        /// templates (repeat for several sets; with --source too).
        #[arg(long = "templates")]
        sets: Vec<String>,
        /// The preceding source's labels, one per input face (.seg).
        #[arg(long = "source-labels")]
        source_labels: Vec<String>,
        /// Or the preceding source's seeds (JSON), segmented first.
        #[arg(long = "source-seeds")]
        source_seeds: Vec<String>,
        /// The meshes to label (several: each to --out-dir/<stem>.seg, the templates
        /// prepared once).
        #[arg(long = "target", required = true, num_args = 1..)]
        targets: Vec<String>,
        /// The labels of a single target, one per input face.
        #[arg(long)]
        out: Option<String>,
        /// A folder for each target's <stem>.seg (made if missing).
        #[arg(long)]
        out_dir: Option<String>,
        /// Write one confidence in [0, 1] per input face (low: likely wrong).
        #[arg(long)]
        confidence_out: Option<String>,
        /// A folder for each target's <stem>.txt of confidences.
        #[arg(long)]
        confidence_out_dir: Option<String>,
        /// auto (fmap for frames in one piece; for frames in many, copy when all mark their lenses
        /// as see-through materials, else aligned: the best measured), fmap (functional map
        /// between the spectra; a target that is a copy of a template, posed, mirrored or
        /// re-meshed, takes that template's labels face for face), aligned (rigid alignment, seeds where the copied labels are
        /// clear), copy (nearest face of the same kind after rigid alignment), nearest or eigen
        /// (seeds carried after rigid alignment: known to be worse; kept for comparison).
        #[arg(long, default_value = "auto")]
        rule: String,
        #[arg(long)]
        timings: bool,
    },
    /// Make one file of labelled meshes to label new frames from: a template set (default),
    /// which `apply` and `transfer --templates` label by transfer, or the report's Method 2
    /// (`--method report`: an MLP on HKS features, known to label new frames worse than
    /// transfer from the same frames, docs/transfer.md; kept as the report's method).
    Train {
        /// A labelled mesh (repeat for several).
        #[arg(long = "mesh", required = true)]
        meshes: Vec<String>,
        /// One .seg per --mesh, in the same order.
        #[arg(long = "labels", required = true)]
        labels: Vec<String>,
        /// Label names, comma-separated (default label0, label1, ...).
        #[arg(long, value_delimiter = ',')]
        names: Option<Vec<String>>,
        /// templates (a template set, .zip) or report (the report's MLP, JSON).
        #[arg(long, default_value = "templates")]
        method: String,
        #[arg(long)]
        out: String,
    },
    /// Label a mesh with what `train` made: a template set (by transfer, rule auto) or a model.
    Apply {
        #[arg(long)]
        model: String,
        mesh: String,
        #[arg(long)]
        out: String,
    },
    /// Score the segmentation methods against human segmentations (PSB layout: off/, seg/).
    Eval {
        dir: String,
        /// Methods to score, comma-separated.
        #[arg(long, default_value = "default,crease-walk,report,random-walk", value_delimiter = ',')]
        methods: Vec<String>,
        /// Seed budgets PER:BORDER, comma-separated.
        #[arg(long, default_value = "10:3,3:1", value_delimiter = ',')]
        budgets: Vec<String>,
        /// Only these model ids, comma-separated.
        #[arg(long, value_delimiter = ',')]
        models: Option<Vec<String>>,
        /// Drop every model's file structure (parts, materials, see-through marks), as an OFF or
        /// STL export of the same frame holds it.
        #[arg(long = "one-part")]
        one_part: bool,
        /// Score the clicking user instead: one click per true part, then one in the largest
        /// wrong region each time; clicks to 95 % and 98 % right, the largest fall.
        #[arg(long)]
        clicks: bool,
        /// How labels follow a click: local (the labels on screen kept where the click does
        /// not compete, as the page does) or full (segmented again from every click).
        #[arg(long, default_value = "local")]
        following: String,
        /// The default method without these stages (comma-separated: mirrored-seeds, cores,
        /// lens-kinds, second-band, merge-seedless, part-fragments, part-labels, part-owners),
        /// for ablations.
        #[arg(long, default_value = "")]
        without: String,
        /// How far a click reaches (a multiple of its depth in its region), for tuning.
        #[arg(long = "click-reach")]
        click_reach: Option<f64>,
    },
    /// Score transfer between the models of a folder against their truth (PSB layout:
    /// DIR/off/ID.off, DIR/TRUTH/ID.lab; or DIR/ID/scene.gltf (or .glb) with DIR/ID/truth.seg): each model
    /// onto every other, and from all others.
    EvalTransfer {
        dir: String,
        /// The truth folder: semantic (front/temple) or semantic3 (temple/rim/bridge).
        #[arg(long, default_value = "semantic")]
        truth: String,
        /// Rules to score, comma-separated.
        #[arg(long, default_value = "auto,copy,nearest", value_delimiter = ',')]
        rules: Vec<String>,
        /// One JSON line per transfer on stderr.
        #[arg(long)]
        verbose: bool,
        /// Then N clicks of a simulated user, each in the largest wrong region, segmenting
        /// again from the clicks and the carried seeds (as the page's Segment after a transfer).
        /// The confidence column stays the transfer's.
        #[arg(long, default_value_t = 0)]
        corrections: usize,
        /// Take the templates from this folder instead (same layouts), each onto every model
        /// of DIR; needs --as.
        #[arg(long)]
        templates: Option<String>,
        /// With --templates: per class of DIR's truth, the templates' class it is scored as, or
        /// `-` to leave it out (real-frames/ against PSB front/temple: 1,0,0,0,-).
        #[arg(long = "as", value_delimiter = ',')]
        score_as: Vec<String>,
        /// With --templates: turn each model's temple pieces (truth class 0) outward by DEG
        /// about their hinges (negative: inward) before carrying labels onto it.
        #[arg(long = "splay-temples", default_value_t = 0.0, allow_negative_numbers = true)]
        splay: f64,
        /// Clear every model's see-through marks (glTF blended or transmissive materials), as
        /// in files whose lenses are drawn opaque.
        #[arg(long = "opaque-lenses")]
        opaque_lenses: bool,
        /// Mirror, turn and scale every target (×1000) before carrying labels onto it, as
        /// another file of the same frame may hold it.
        #[arg(long)]
        posed: bool,
        /// Drop every model's file structure (parts, materials, see-through marks), as an OFF or
        /// STL export of the same frame holds it.
        #[arg(long = "one-part")]
        one_part: bool,
        /// Cut every model apart where its truth changes (PSB fronts and temples become pieces
        /// of their own), as a file of separate pieces holds a frame.
        #[arg(long = "split-at-truth")]
        split_at_truth: bool,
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
