#[derive(fmu_src::Parameters)]
pub struct P {
    /// One variable, a stride
    #[fmu(vr = 1, stride = 10)]
    pub a: f64,
}
fn main() {}
