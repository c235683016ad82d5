//! `cel-samplegen [DIR]`: writes the bundled samples (default `samples/`).
//! Exit codes as celkit's: 0 written, 2 could not write.

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "Writes celkit's bundled samples, deterministically.\n\n\
                     Usage: cel-samplegen [DIR]   (default: samples)\n\n\
                     Example:\n  cargo run -p cel-samplegen -- samples";

fn run() -> anyhow::Result<()> {
    let mut args = std::env::args_os().skip(1);
    let out = match args.next() {
        Some(a) if a == "--help" || a == "-h" => {
            println!("{USAGE}");
            return Ok(());
        }
        Some(a) => PathBuf::from(a),
        None => PathBuf::from("samples"),
    };
    if let Some(extra) = args.next() {
        anyhow::bail!("unexpected argument {extra:?}\n\n{USAGE}");
    }
    for path in cel_samplegen::generate(&out)? {
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cel-samplegen: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
