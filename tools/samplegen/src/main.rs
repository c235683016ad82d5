//! `cel-samplegen [DIR]`: writes the bundled samples (default `samples/`).

use std::path::PathBuf;

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args_os().skip(1);
    let out = match args.next() {
        Some(a) if a == "--help" || a == "-h" => {
            println!(
                "Writes celkit's bundled samples, deterministically.\n\n\
                 Usage: cel-samplegen [DIR]   (default: samples)\n\n\
                 Example:\n  cargo run -p cel-samplegen -- samples"
            );
            return Ok(());
        }
        Some(a) => PathBuf::from(a),
        None => PathBuf::from("samples"),
    };
    if let Some(extra) = args.next() {
        anyhow::bail!("unexpected argument {extra:?}; usage: cel-samplegen [DIR]");
    }
    let written = cel_samplegen::generate(&out)?;
    for path in &written {
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
