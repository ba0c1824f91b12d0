#[derive(fmu_src::Parameters)]
pub struct P {
    /// An index with no lower bound
    #[fmu(vr = 1)]
    pub a: usize,
}
fn main() {}
