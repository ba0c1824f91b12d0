#[derive(fmu_src::Parameters)]
pub struct P {
    /// No value reference
    #[fmu(unit = "m")]
    pub a: f64,
}
fn main() {}
