#[derive(fmu_src::Parameters)]
pub struct Q {
    /// A value
    #[fmu(vr = 0)]
    pub v: f64,
}
#[derive(fmu_src::Parameters)]
pub struct P {
    #[fmu(group, vr = 100, stride = 10, prefix = "q.")]
    pub qs: [Q; 2],
}
fn main() {}
