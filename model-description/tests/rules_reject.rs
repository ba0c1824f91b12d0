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
    (
        "output depending on a parameter",
        r#"<Unknown index="11" dependencies="9 10"/>"#,
        r#"<Unknown index="11" dependencies="1 10"/>"#,
        "Outputs index 11: dependency 'x_clog' is not a known of that phase",
    ),
    (
        "initial unknown depending on a calculated output",
        r#"<Unknown index="11" dependencies="1 2 3 9 10"/>"#,
        r#"<Unknown index="11" dependencies="1 2 3 9 12"/>"#,
        "InitialUnknowns index 11: dependency 'penetration' is not a known of that phase",
    ),
    (
        "Integer min above max",
        r#"<Integer/>"#,
        r#"<Integer min="5" max="1"/>"#,
        "variable 'breakthroughs': min 5 > max 1",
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

/// Edits (several replacements each) that leave the description valid: the edges of
/// each rule, where a rule written with the wrong comparison would complain.
const STILL_VALID: &[(&str, &[(&str, &str)])] = &[
    (
        "stop time equal to the start time",
        &[(r#"stopTime="10""#, r#"stopTime="0""#)],
    ),
    (
        "Real min = max = start",
        &[(
            r#"<Real unit="N" min="0" start="20"/>"#,
            r#"<Real unit="N" min="20" max="20" start="20"/>"#,
        )],
    ),
    (
        "Integer min = max",
        &[(r#"<Integer/>"#, r#"<Integer min="0" max="0"/>"#)],
    ),
    (
        "Integer min < max",
        &[(r#"<Integer/>"#, r#"<Integer min="0" max="1"/>"#)],
    ),
    (
        "an exact Integer output with start = min, not an initial unknown",
        &[
            (
                EXACT_FROM,
                r#"variability="discrete" initial="exact">
      <Integer min="0" max="1" start="0"/>"#,
            ),
            (INITIAL_14, INITIAL_WITHOUT_14),
        ],
    ),
    (
        "an exact Integer output with start = max",
        &[
            (
                EXACT_FROM,
                r#"variability="discrete" initial="exact">
      <Integer min="0" max="1" start="1"/>"#,
            ),
            (INITIAL_14, INITIAL_WITHOUT_14),
        ],
    ),
];

const EXACT_FROM: &str = r#"variability="discrete">
      <Integer/>"#;
const INITIAL_14: &str = r#"      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies="1 2 3 9 10"/>"#;
const INITIAL_WITHOUT_14: &str = r#"      <Unknown index="13" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies="1 2 3 9 10"/>"#;

/// Replacements applied in order to the fixture.
type Edits = &'static [(&'static str, &'static str)];

/// Broken edits with several replacements.
const BROKEN_MULTI: &[(&str, Edits, &str)] = &[
    (
        "Integer start below min",
        &[
            (
                EXACT_FROM,
                r#"variability="discrete" initial="exact">
      <Integer min="0" max="1" start="-1"/>"#,
            ),
            (INITIAL_14, INITIAL_WITHOUT_14),
        ],
        "variable 'breakthroughs': start -1 outside [min, max]",
    ),
    (
        "Integer start above max",
        &[
            (
                EXACT_FROM,
                r#"variability="discrete" initial="exact">
      <Integer min="0" max="1" start="5"/>"#,
            ),
            (INITIAL_14, INITIAL_WITHOUT_14),
        ],
        "variable 'breakthroughs': start 5 outside [min, max]",
    ),
];

fn apply(case: &str, edits: &[(&str, &str)]) -> ModelDescription {
    let mut text = VALID.to_string();
    for (from, to) in edits {
        assert_eq!(
            text.matches(from).count(),
            1,
            "{case}: '{from}' is not unique"
        );
        text = text.replacen(from, to, 1);
    }
    ModelDescription::from_xml(&text).unwrap_or_else(|e| panic!("{case}: does not parse: {e:?}"))
}

#[test]
fn edge_cases_of_every_rule_stay_valid() {
    for (case, edits) in STILL_VALID {
        assert_eq!(
            rules::check(&apply(case, edits)),
            Vec::<String>::new(),
            "{case}"
        );
    }
}

#[test]
fn multi_edit_breakages_are_rejected() {
    for (case, edits, expected) in BROKEN_MULTI {
        let problems = rules::check(&apply(case, edits));
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "{case}: no problem containing '{expected}' in {problems:?}"
        );
    }
}
