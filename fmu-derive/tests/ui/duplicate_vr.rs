#[derive(fmu_src::Parameters)]
pub struct P {
    /// Three elements at 10, 11, 12
    #[fmu(vr = 10, name = "a[{}]")]
    pub a: [f64; 3],
    /// Clashes with a[3]
    #[fmu(vr = 12)]
    pub b: f64,
}
fn main() {}
