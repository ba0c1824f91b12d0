//! Descriptions written by other tools use simple types of every base type and Enumeration
//! variables (the Reference FMUs' Feedthrough does). The exporter writes none, but fmu-check
//! reads third-party descriptions with this crate: they must parse, and the rules must
//! judge them (and reject a broken one).
use model_description::{rules, ModelDescription, VariableKind};

const DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Selector" guid="{5e1ec70a-0000-4000-8000-000000000001}" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Selector" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <SimpleType name="Mode" description="What the selector does">
      <Enumeration>
        <Item name="off" value="1" description="nothing"/>
        <Item name="on" value="2"/>
        <Item name="auto" value="5"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Count">
      <Integer min="0" max="9"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length"/>
    </SimpleType>
    <SimpleType name="Flag">
      <Boolean/>
    </SimpleType>
    <SimpleType name="Label">
      <String/>
    </SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="mode" valueReference="1" causality="input" variability="discrete">
      <Enumeration declaredType="Mode" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="chosen" valueReference="2" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="Mode"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn simple_types_of_every_base_type_and_enumeration_variables_parse_and_pass() {
    let md = ModelDescription::from_xml(DESCRIPTION).expect("parses");
    let types = &md.type_definitions.as_ref().unwrap().simple_types;
    assert_eq!(types.len(), 5);
    let mode = types[0].enumeration.as_ref().expect("an Enumeration type");
    assert_eq!(
        mode.items
            .iter()
            .map(|i| (i.name.as_str(), i.value))
            .collect::<Vec<_>>(),
        [("off", 1), ("on", 2), ("auto", 5)]
    );
    assert_eq!(types[1].integer.as_ref().unwrap().max, Some(9));
    assert_eq!(
        types[2].real.as_ref().unwrap().quantity.as_deref(),
        Some("Length")
    );
    assert!(types[3].boolean.is_some() && types[4].string.is_some());
    match &md.model_variables.variables[0].kind {
        VariableKind::Enumeration(e) => {
            assert_eq!((e.declared_type.as_str(), e.start), ("Mode", Some(5)));
        }
        k => panic!("mode parsed as {k:?}"),
    }
    assert_eq!(
        md.model_variables.variables[0].start_text().as_deref(),
        Some("5")
    );
    assert_eq!(rules::check(&md), Vec::<String>::new());
}

#[test]
fn a_broken_enumeration_is_named() {
    for (what, from, to, expected) in [
        (
            "start not an item",
            r#"declaredType="Mode" start="5""#,
            r#"declaredType="Mode" start="3""#,
            "start 3 is not an item of 'Mode'",
        ),
        (
            "undeclared type",
            r#"<Enumeration declaredType="Mode"/>"#,
            r#"<Enumeration declaredType="Length"/>"#,
            "declaredType 'Length' is not an Enumeration type",
        ),
        (
            "two base types",
            r#"<Integer min="0" max="9"/>"#,
            r#"<Integer min="0" max="9"/><Boolean/>"#,
            "type 'Count' must have exactly one base type",
        ),
        (
            "a value twice",
            r#"<Item name="auto" value="5"/>"#,
            r#"<Item name="auto" value="2"/>"#,
            "enumeration type 'Mode': the value 2 is used twice",
        ),
        (
            "an item name twice",
            r#"<Item name="auto" value="5"/>"#,
            r#"<Item name="on" value="5"/>"#,
            "enumeration type 'Mode': the item name 'on' is used twice",
        ),
        (
            "start above max",
            r#"declaredType="Mode" start="5""#,
            r#"declaredType="Mode" max="2" start="5""#,
            "start 5 outside [min, max]",
        ),
        (
            "min above max",
            r#"declaredType="Mode" start="5""#,
            r#"declaredType="Mode" min="5" max="2" start="5""#,
            "min 5 > max 2",
        ),
        (
            "continuous enumeration",
            r#"causality="input" variability="discrete""#,
            r#"causality="input" variability="continuous""#,
            "an Enumeration cannot be continuous",
        ),
    ] {
        assert_eq!(DESCRIPTION.matches(from).count(), 1, "{what}: {from}");
        let md = ModelDescription::from_xml(&DESCRIPTION.replace(from, to)).expect(what);
        let errs = rules::check(&md);
        assert!(
            errs.iter().any(|e| e.contains(expected)),
            "{what}: {errs:?}"
        );
    }
}

#[test]
fn a_real_variable_of_an_enumeration_type_is_named_as_such() {
    let xml = DESCRIPTION.replace(
        r#"<ScalarVariable name="chosen""#,
        r#"<ScalarVariable name="gain" valueReference="3" causality="parameter" variability="fixed">
      <Real declaredType="Mode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="chosen""#,
    );
    let md = ModelDescription::from_xml(&xml).expect("parses");
    let errs = rules::check(&md);
    assert!(
        errs.iter()
            .any(|e| e.contains("declaredType 'Mode' is not a Real type")),
        "{errs:?}"
    );
}
