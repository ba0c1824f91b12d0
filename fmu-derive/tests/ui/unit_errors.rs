#[derive(fmu_src::Parameters)]
pub struct P {
    /// Thermal conductance, with the product written wrongly
    #[fmu(vr = 1, unit = "W/m2/K")]
    pub a: f64,
    /// A flow shown in a display unit of another quantity
    #[fmu(vr = 2, unit = "kg/s", display = "kg/K")]
    pub b: f64,
    /// A pressure shown in an unknown display unit
    #[fmu(vr = 3, unit = "Pa", display = "psig")]
    pub c: f64,
    /// Fine: a unit expression and its display unit
    #[fmu(vr = 4, unit = "J/(kg.K)", display = "kJ/(kg.K)")]
    pub d: f64,
    /// Fine at compile time: a bare name may be one of the model's own units
    #[fmu(vr = 5, unit = "furlong")]
    pub e: f64,
}
fn main() {}
