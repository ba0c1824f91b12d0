#[derive(fmu_src::Parameters)]
pub struct P {
    /// A state cannot be tuned by the host
    #[fmu(vr = 1, state, tunable)]
    pub x: f64,
}
fn main() {}
