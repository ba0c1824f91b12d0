#[derive(fmu_src::Parameters)]
pub struct P {
    /// Both
    #[fmu(vr = 1, tunable, input)]
    pub a: f64,
}
fn main() {}
