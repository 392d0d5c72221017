//! `gearwear` command-line tool. Display units at this edge: rpm, N m, mm/µm in text output;
//! JSON and CSV outputs are SI.

mod common;
mod compliance;
mod fmu;
mod ltca;
mod sweep;
mod wear;

use clap::{Parser, Subcommand};
use common::ConfigArgs;

#[derive(Parser)]
#[command(
    name = "gearwear",
    version = gearwear::VERSION,
    about = "Dynamic wear prediction of helical gear pairs (Yuan et al. 2025)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the gear pair geometry (ISO 21771).
    Info {
        #[command(flatten)]
        config: ConfigArgs,
        /// Print JSON (SI units).
        #[arg(long)]
        json: bool,
        /// Inertias of the neighbours at flange_a and flange_b [kg m^2] for the stable
        /// communication step of the coupled interfaces (default: the parameters
        /// neighbour.input_inertia, neighbour.output_inertia).
        #[arg(long, value_delimiter = ',', value_name = "A,B")]
        neighbour_inertia: Option<Vec<f64>>,
    },
    /// Print the parameter table (names, units, ranges) as Markdown.
    Params,
    /// Loaded tooth contact analysis over one mesh cycle.
    Ltca(ltca::LtcaArgs),
    /// Slice-model tooth compliance at given profile/face positions (FE calibration).
    Compliance(compliance::ComplianceArgs),
    /// RMS of the dynamic transmission error versus input speed.
    Sweep(sweep::SweepArgs),
    /// Dynamic wear evolution.
    Wear(wear::WearArgs),
    /// Print (or write) the FMU's modelDescription.xml generated from the variable table.
    ModelDescription(fmu::ModelDescriptionArgs),
    /// Export an FMU whose start values and bundled parameters are the given configuration.
    Export(fmu::ExportArgs),
}

fn main() {
    fixed_mmap_threshold();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Info {
            config,
            json,
            neighbour_inertia,
        } => ltca::info(&config, json, neighbour_inertia),
        Command::Params => {
            print!("{}", gearwear::params::parameters_markdown());
            Ok(())
        }
        Command::Ltca(a) => ltca::run(&a),
        Command::Compliance(a) => compliance::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Wear(a) => wear::run(&a),
        Command::ModelDescription(a) => fmu::model_description(&a),
        Command::Export(a) => fmu::export(&a),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

/// glibc raises its mmap threshold to the size of each large block freed, after which replaced
/// LTCA tables (≈ 1.5 MB) come from the fragmenting heap: keep the threshold at its 128 kB
/// default so that they are mapped and returned whole (peak RSS of long wear runs).
fn fixed_mmap_threshold() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets an allocator parameter; called before any other thread exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 128 * 1024);
    }
}
