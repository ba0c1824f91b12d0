#[derive(fmu_src::Parameters)]
pub struct P {
    /// Position, not marked as a state
    #[fmu(vr = 1, output)]
    pub x: f64,
    /// Its derivative
    #[fmu(vr = 2, derivative_of = x)]
    pub dx: f64,
}
fn main() {}
