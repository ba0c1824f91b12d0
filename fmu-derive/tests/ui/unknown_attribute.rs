#[derive(fmu_src::Parameters)]
pub struct P {
    /// Misspelt
    #[fmu(vr = 1, unti = "m")]
    pub a: f64,
}
fn main() {}
