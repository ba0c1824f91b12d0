//! Every validator rule shown to reject: a valid description (`fixtures/valid.xml`, a
//! copy of ClogContact's) is broken one way at a time, and [`rules::check`] must name
//! the problem. A `check` that returned nothing, or skipped a rule, fails here.
use model_description::{rules, ModelDescription};

const VALID: &str = include_str!("fixtures/valid.xml");

/// (case, text replaced once, replacement, expected message fragment)
const BROKEN: &[(&str, &str, &str, &str)] = &[
    (
        "duplicate name",
        r#"name="damping""#,
        r#"name="stiffness""#,
        "variable 'stiffness': the name is used twice",
    ),
    (
        "duplicate value reference",
        r#"valueReference="3""#,
        r#"valueReference="2""#,
        "value reference 2 is used twice",
    ),
    (
        "unstructured name",
        r#"name="damping""#,
        r#"name="2damping""#,
        "variable '2damping': not a structured name",
    ),
    (
        "illegal causality/variability",
        r#"name="x_clog" valueReference="1" description="Position of the clog face along X" causality="parameter" variability="fixed""#,
        r#"name="x_clog" valueReference="1" causality="parameter" variability="continuous""#,
        "causality parameter with variability continuous is illegal",
    ),
    (
        "constant input",
        r#"causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="2.656"/>"#,
        r#"causality="input" variability="constant">
      <Real unit="m" displayUnit="mm" start="2.656"/>"#,
        "causality input with variability constant is illegal",
    ),
    (
        "illegal initial",
        r#"description="Position of the clog face along X" causality="parameter" variability="fixed""#,
        r#"description="Position of the clog face along X" causality="parameter" variability="fixed" initial="calculated""#,
        "initial=calculated is illegal for parameter/fixed",
    ),
    (
        "calculated output with a start",
        r#"<Real unit="s"/>"#,
        r#"<Real unit="s" start="1"/>"#,
        "variable 'breakthrough_time'",
    ),
    (
        "missing start",
        r#"<Real unit="m" displayUnit="mm" start="2.756"/>"#,
        r#"<Real unit="m" displayUnit="mm"/>"#,
        "variable 'x_clog': needs a start value",
    ),
    (
        "unknown unit",
        r#"<Real unit="N.s/m" min="0" start="500"/>"#,
        r#"<Real unit="furlong" min="0" start="500"/>"#,
        "unit 'furlong' is not in UnitDefinitions",
    ),
    (
        "unknown display unit",
        r#"displayUnit="N/mm""#,
        r#"displayUnit="N/km""#,
        "display unit 'N/km' is not defined for unit 'N/m'",
    ),
    (
        "display unit without unit",
        r#"<Real unit="N.s/m" min="0" start="500"/>"#,
        r#"<Real displayUnit="mm" min="0" start="500"/>"#,
        "variable 'damping': displayUnit without unit",
    ),
    (
        "min above max",
        r#"<Real unit="N" min="0" start="20"/>"#,
        r#"<Real unit="N" min="30" max="10" start="20"/>"#,
        "variable 'friction_force': min 30 > max 10",
    ),
    (
        "start outside [min, max]",
        r#"min="0.001" start="200000""#,
        r#"min="0.001" max="1" start="200000""#,
        "variable 'stiffness': start 200000 outside [min, max]",
    ),
    (
        "start NaN",
        r#"<Real unit="N" min="1e-6" start="200"/>"#,
        r#"<Real unit="N" start="NaN"/>"#,
        "variable 'breakthrough_force': start is NaN",
    ),
    (
        "continuous Integer",
        r#"causality="output" variability="discrete">
      <Integer/>"#,
        r#"causality="output" variability="continuous">
      <Integer/>"#,
        "variable 'breakthroughs': an Integer cannot be continuous",
    ),
    (
        "continuous Boolean",
        r#"causality="output" variability="discrete">
      <Boolean/>"#,
        r#"causality="output" variability="continuous">
      <Boolean/>"#,
        "variable 'broken': a Boolean or String cannot be continuous",
    ),
    (
        "undefined declared type",
        r#"<Real unit="N" min="0" start="20"/>"#,
        r#"<Real declaredType="Force" min="0" start="20"/>"#,
        "declaredType 'Force' is not defined",
    ),
    (
        "dependency on no variable",
        r#"<Unknown index="11" dependencies="9 10"/>"#,
        r#"<Unknown index="11" dependencies="9 99"/>"#,
        "Outputs index 11: dependency 99 is not a variable",
    ),
    (
        "dependency on an output",
        r#"<Unknown index="11" dependencies="9 10"/>"#,
        r#"<Unknown index="11" dependencies="9 12"/>"#,
        "dependency 'penetration' is not a known of that phase",
    ),
    (
        "output missing from ModelStructure",
        r#"      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
    </Outputs>"#,
        r#"      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
    </Outputs>"#,
        "ModelStructure/Outputs lists",
    ),
    (
        "an initial unknown missing",
        r#"      <Unknown index="16" dependencies="1 2 3 9 10"/>
    </InitialUnknowns>"#,
        "    </InitialUnknowns>",
        "ModelStructure/InitialUnknowns lists",
    ),
    (
        "duplicate log category",
        r#"<Category name="logContact""#,
        r#"<Category name="logAll""#,
        "log category 'logAll' is declared twice",
    ),
    (
        "stop before start",
        r#"<DefaultExperiment startTime="0" stopTime="10""#,
        r#"<DefaultExperiment startTime="0" stopTime="-1""#,
        "DefaultExperiment: stopTime before startTime",
    ),
    (
        "zero step size",
        r#"stepSize="0.01""#,
        r#"stepSize="0""#,
        "DefaultExperiment: stepSize must be positive",
    ),
];

#[test]
fn the_valid_fixture_passes() {
    let md = ModelDescription::from_xml(VALID).expect("the fixture parses");
    assert_eq!(rules::check(&md), Vec::<String>::new());
}

#[test]
fn every_broken_description_is_rejected_with_its_message() {
    for (case, from, to, expected) in BROKEN {
        assert_eq!(
            VALID.matches(from).count(),
            1,
            "{case}: '{from}' is not unique in the fixture"
        );
        let text = VALID.replacen(from, to, 1);
        let md = ModelDescription::from_xml(&text)
            .unwrap_or_else(|e| panic!("{case}: the broken fixture does not parse: {e:?}"));
        let problems = rules::check(&md);
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "{case}: no problem containing '{expected}' in {problems:?}"
        );
    }
}
