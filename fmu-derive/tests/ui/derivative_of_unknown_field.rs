#[derive(fmu_src::Parameters)]
pub struct P {
    /// Position
    #[fmu(vr = 1, state)]
    pub x: f64,
    /// The derivative of a field that is not there
    #[fmu(vr = 2, derivative_of = position)]
    pub dx: f64,
}
fn main() {}
