//! The rules on continuous states (FMI 2.0 §2.2.8): a small Model Exchange description with
//! one state x, its derivative, an input u and a parameter k, broken one way at a time.
use model_description::{rules, ModelDescription, VariableKind};

const VALID: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Lag" guid="{00000000-0000-0000-0000-000000000001}">
  <ModelExchange modelIdentifier="Lag"/>
  <CoSimulation modelIdentifier="Lag"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="local" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2" causality="local" variability="continuous">
      <Real derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="3" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="4" causality="parameter" variability="fixed">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="5" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="6" causality="parameter" variability="fixed">
      <Integer min="0" max="9" start="3"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="1 3"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 3 4"/>
      <Unknown index="5" dependencies="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

fn edited(edits: &[(&str, &str)]) -> ModelDescription {
    let mut text = VALID.to_string();
    for (from, to) in edits {
        assert_eq!(text.matches(from).count(), 1, "'{from}' is not unique");
        text = text.replacen(from, to, 1);
    }
    ModelDescription::from_xml(&text).unwrap_or_else(|e| panic!("does not parse: {e:?}"))
}

#[test]
fn a_description_with_a_state_passes() {
    assert_eq!(rules::check(&edited(&[])), Vec::<String>::new());
    // a state with initial = approx is an initial unknown of its own (§2.2.8)
    let approx = edited(&[
        (
            r#"name="x" valueReference="1" causality="local" variability="continuous" initial="exact""#,
            r#"name="x" valueReference="1" causality="local" variability="continuous" initial="approx""#,
        ),
        // x is no longer a known of initialisation: what depended on it depends on k
        (
            r#"<Unknown index="2" dependencies="1 3 4"/>
      <Unknown index="5" dependencies="1"/>"#,
            r#"<Unknown index="1" dependencies="4"/>
      <Unknown index="2" dependencies="3 4"/>
      <Unknown index="5" dependencies="4"/>"#,
        ),
    ]);
    assert_eq!(rules::check(&approx), Vec::<String>::new());
    // an output may also depend on a local variable that is not a state (the rule takes
    // locals as knowns of the continuous phase)
    let on_local = edited(&[(
        r#"<Unknown index="5" dependencies="1"/>
    </Outputs>"#,
        r#"<Unknown index="5" dependencies="1 2"/>
    </Outputs>"#,
    )]);
    assert_eq!(rules::check(&on_local), Vec::<String>::new());
}

/// Text replaced once, and its replacement.
type Edits = &'static [(&'static str, &'static str)];

/// (case, edits, expected message fragment)
const BROKEN: &[(&str, Edits, &str)] = &[
    (
        "derivative of a discrete variable",
        &[(
            r#"name="x" valueReference="1" causality="local" variability="continuous""#,
            r#"name="x" valueReference="1" causality="local" variability="discrete""#,
        )],
        "derivative = 1 is not a continuous Real variable",
    ),
    (
        "derivative of an Integer",
        &[(r#"<Real derivative="1"/>"#, r#"<Real derivative="6"/>"#)],
        "derivative = 6 is not a continuous Real variable",
    ),
    (
        "derivative of nothing",
        &[(r#"<Real derivative="1"/>"#, r#"<Real derivative="9"/>"#)],
        "derivative = 9 is not a continuous Real variable",
    ),
    (
        "two derivatives of one state",
        &[
            (
                r#"<ScalarVariable name="y" valueReference="5" causality="output" variability="continuous">
      <Real/>"#,
                r#"<ScalarVariable name="y" valueReference="5" causality="output" variability="continuous">
      <Real derivative="1"/>"#,
            ),
            (
                r#"<Unknown index="2" dependencies="1 3"/>"#,
                r#"<Unknown index="2" dependencies="1 3"/><Unknown index="5" dependencies="1"/>"#,
            ),
        ],
        "state 1 has a second derivative variable",
    ),
    (
        "Derivatives not listing the derivative",
        &[(
            r#"<Derivatives>
      <Unknown index="2" dependencies="1 3"/>
    </Derivatives>"#,
            "",
        )],
        "ModelStructure/Derivatives lists [], the state derivatives are [2]",
    ),
    (
        "a state without Model Exchange",
        &[(r#"<ModelExchange modelIdentifier="Lag"/>"#, "")],
        "state derivatives are declared but there is no <ModelExchange>",
    ),
    (
        "an approx state missing from InitialUnknowns",
        &[(
            r#"name="x" valueReference="1" causality="local" variability="continuous" initial="exact""#,
            r#"name="x" valueReference="1" causality="local" variability="continuous" initial="approx""#,
        )],
        "ModelStructure/InitialUnknowns lists [2, 5], expected [1, 2, 5]",
    ),
    (
        "the derivative missing from InitialUnknowns",
        &[(r#"<Unknown index="2" dependencies="1 3 4"/>"#, "")],
        "ModelStructure/InitialUnknowns lists [5], expected [2, 5]",
    ),
    (
        "a derivative depending on a parameter",
        &[(
            r#"<Unknown index="2" dependencies="1 3"/>"#,
            r#"<Unknown index="2" dependencies="1 3 4"/>"#,
        )],
        "Derivatives index 2: dependency 'k' is not a known of that phase",
    ),
];

#[test]
fn every_broken_state_rule_is_named() {
    for (case, edits, expected) in BROKEN {
        let problems = rules::check(&edited(edits));
        assert!(
            problems.iter().any(|p| p.contains(expected)),
            "{case}: no problem containing '{expected}' in {problems:?}"
        );
    }
}

#[test]
fn integer_range_reads_integers_and_enumerations_only() {
    let md = edited(&[]);
    let kind = |name: &str| {
        &md.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .kind
    };
    assert_eq!(kind("n").integer_range(), Some((Some(0), Some(9), Some(3))));
    assert_eq!(kind("k").integer_range(), None);
    let e = VariableKind::Enumeration(model_description::EnumerationVariable {
        declared_type: "E".into(),
        min: Some(1),
        max: Some(4),
        start: Some(2),
        ..Default::default()
    });
    assert_eq!(e.integer_range(), Some((Some(1), Some(4), Some(2))));
}
