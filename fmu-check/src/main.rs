//! `fmu-check FMU [--sequences N] [--seed S] [--steps N] [--json FILE] [--preload LIB]`: runs every
//! check on an FMI 2.0 Co-Simulation FMU, prints the report, writes it as JSON when
//! asked, and exits with 1 when the FMU deviates from the standard (2 on bad usage).
fn main() {
    std::process::exit(fmu_check::cli::run(std::env::args().skip(1).collect()))
}
