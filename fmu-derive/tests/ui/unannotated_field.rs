#[derive(fmu_src::Parameters)]
pub struct P {
    /// Annotated
    #[fmu(vr = 1)]
    pub a: f64,
    /// Forgotten
    pub b: f64,
}
fn main() {}
