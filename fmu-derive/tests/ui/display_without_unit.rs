#[derive(fmu_src::Parameters)]
pub struct P {
    /// Display unit alone
    #[fmu(vr = 1, display = "mm")]
    pub a: f64,
}
fn main() {}
