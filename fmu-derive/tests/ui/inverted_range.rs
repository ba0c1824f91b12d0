#[derive(fmu_src::Parameters)]
pub struct P {
    /// min above max
    #[fmu(vr = 1, min = 2.0, max = -1.0)]
    pub a: f64,
}
fn main() {}
