//! `cargo run --release -p leachate-robot-fmu --example package -- package OUT linux64=LIB`:
//! what `cargo fmu build`'s generated helper runs, for `make demo` (see Cargo.toml).
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(fmu_package::helper_main(
        fmu_package::entry::<LeachateRobot::LeachateRobot>(),
        &args,
    ));
}
