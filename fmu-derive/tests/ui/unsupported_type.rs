#[derive(fmu_src::Parameters)]
pub struct P {
    /// Not a variable type
    #[fmu(vr = 1)]
    pub a: f32,
}
fn main() {}
