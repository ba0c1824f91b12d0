#[derive(fmu_src::Parameters)]
pub struct P {
    /// A Boolean with a unit
    #[fmu(vr = 1, unit = "m")]
    pub a: bool,
}
fn main() {}
