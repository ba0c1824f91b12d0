#[derive(fmu_src::Parameters)]
pub struct P {
    /// Five elements, one name
    #[fmu(vr = 1, name = "a")]
    pub a: [f64; 5],
}
fn main() {}
