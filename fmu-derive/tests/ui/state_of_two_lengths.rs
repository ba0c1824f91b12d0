#[derive(fmu_src::Parameters)]
pub struct P {
    /// Three positions
    #[fmu(vr = 1, state, name = "x[{}]")]
    pub x: [f64; 3],
    /// Two derivatives
    #[fmu(vr = 10, name = "dx[{}]", derivative_of = x)]
    pub dx: [f64; 2],
}
fn main() {}
