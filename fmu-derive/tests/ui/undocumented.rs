#[derive(fmu_src::Parameters)]
pub struct P {
    #[fmu(vr = 1)]
    pub a: f64,
}
fn main() {}
