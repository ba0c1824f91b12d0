use fmu_src::{Block, Parameters};

// a derive error is the only error: the struct's uses still compile
#[derive(fmu_src::Parameters)]
pub struct P {
    /// A unit written wrongly
    #[fmu(vr = 1, unit = "N m")]
    pub a: f64,
}

fn main() {
    let v = P::variables(&Block::new("", 0, |m: &P| m, |m: &mut P| m));
    assert!(v.is_empty() && P::VR_A == 1);
}
