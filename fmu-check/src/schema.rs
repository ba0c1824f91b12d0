//! Which elements may appear where in an FMI 2.0 `modelDescription.xml`, written from the
//! standard's schema (FMI 2.0.4 §2.2, fmi2ModelDescription.xsd and the schema files it
//! includes), independently of the exporter's `model_description` types: those ignore an
//! element they do not know, so a description the schema refuses could pass their rules.
//! Only names and nesting are checked here (not order or counts); inside `<Tool>`, whose
//! content the schema leaves open (`xs:any`), nothing is.
use quick_xml::events::Event;
use quick_xml::Reader;

/// The elements the schema allows as children of `parent` (`None`: the parent is not an
/// element of the schema at all).
fn children(parent: &str, grandparent: &str) -> Option<&'static [&'static str]> {
    Some(match (parent, grandparent) {
        ("", _) => &["fmiModelDescription"],
        ("fmiModelDescription", _) => &[
            "ModelExchange",
            "CoSimulation",
            "UnitDefinitions",
            "TypeDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "VendorAnnotations",
            "ModelVariables",
            "ModelStructure",
        ],
        ("ModelExchange" | "CoSimulation", _) => &["SourceFiles"],
        ("SourceFiles", _) => &["File"],
        ("UnitDefinitions", _) => &["Unit"],
        ("Unit", _) => &["BaseUnit", "DisplayUnit"],
        ("TypeDefinitions", _) => &["SimpleType"],
        ("SimpleType", _) => &["Real", "Integer", "Boolean", "String", "Enumeration"],
        ("Enumeration", "SimpleType") => &["Item"],
        ("LogCategories", _) => &["Category"],
        ("VendorAnnotations" | "Annotations", _) => &["Tool"],
        ("ModelVariables", _) => &["ScalarVariable"],
        ("ScalarVariable", _) => &[
            "Real",
            "Integer",
            "Boolean",
            "String",
            "Enumeration",
            "Annotations",
        ],
        ("ModelStructure", _) => &["Outputs", "Derivatives", "InitialUnknowns"],
        ("Outputs" | "Derivatives" | "InitialUnknowns", _) => &["Unknown"],
        // elements without children
        (
            "File" | "BaseUnit" | "DisplayUnit" | "Category" | "DefaultExperiment" | "Item"
            | "Unknown" | "Real" | "Integer" | "Boolean" | "String" | "Enumeration",
            _,
        ) => &[],
        _ => return None,
    })
}

/// Every element of `xml` the FMI 2.0 schema does not allow where it stands, as
/// "<Bogus> inside <ModelVariables> (line 47)".
pub fn misplaced_elements(xml: &str) -> Vec<String> {
    let mut reader = Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut problems = Vec::new();
    // depth of a <Tool> whose content is open, if inside one
    let mut open_from: Option<usize> = None;
    loop {
        let pos = reader.buffer_position() as usize;
        let line = || xml[..pos.min(xml.len())].matches('\n').count() + 1;
        let (name, empty) = match reader.read_event() {
            Ok(Event::Start(e)) => (e.name().into_inner().to_string(), false),
            Ok(Event::Empty(e)) => (e.name().into_inner().to_string(), true),
            Ok(Event::End(_)) => {
                path.pop();
                if open_from.is_some_and(|d| path.len() < d) {
                    open_from = None;
                }
                continue;
            }
            Ok(Event::Eof) => break,
            Ok(_) => continue,
            Err(e) => {
                problems.push(format!("the XML does not parse at line {}: {e}", line()));
                break;
            }
        };
        if open_from.is_none() {
            let parent = path.last().map_or("", String::as_str);
            let grandparent = path.len().checked_sub(2).map_or("", |i| path[i].as_str());
            let allowed = children(parent, grandparent).unwrap_or(&[]);
            if !allowed.contains(&name.as_str()) {
                let inside = if parent.is_empty() {
                    "as the root element".to_string()
                } else {
                    format!("inside <{parent}>")
                };
                problems.push(format!(
                    "<{name}> {inside} (line {}), which the FMI 2.0 schema does not allow there",
                    line()
                ));
            }
            if name == "Tool" && !empty {
                open_from = Some(path.len() + 1);
            }
        }
        if !empty {
            path.push(name);
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_valid_skeleton_passes_and_each_misplaced_element_is_named() {
        let ok = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"><SourceFiles><File name="a.c"/></SourceFiles></CoSimulation>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit></UnitDefinitions>
  <TypeDefinitions><SimpleType name="E"><Enumeration><Item name="a" value="1"/></Enumeration></SimpleType></TypeDefinitions>
  <VendorAnnotations><Tool name="t"><Anything><Goes/></Anything></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real/><Annotations><Tool name="t"><Free/></Tool></Annotations></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
        assert_eq!(misplaced_elements(ok), Vec::<String>::new());
        let bad = ok
            .replace("<ModelVariables>", "<ModelVariables><Bogus/>")
            .replace("<Real/>", "<Real><Item/></Real>");
        let p = misplaced_elements(&bad);
        assert_eq!(p.len(), 2, "{p:?}");
        assert!(
            p[0].starts_with("<Bogus> inside <ModelVariables> (line 7)"),
            "{p:?}"
        );
        assert!(p[1].starts_with("<Item> inside <Real>"), "{p:?}");
        // an empty <Tool/> opens nothing: what follows it is checked
        let after_tool = ok.replace(
            "<VendorAnnotations><Tool name=\"t\"><Anything><Goes/></Anything></Tool>",
            "<VendorAnnotations><Tool name=\"t\"/><Bogus/>",
        );
        assert_eq!(misplaced_elements(&after_tool).len(), 1, "{after_tool}");
        // an enumeration's items belong to its type, not to a variable
        let item = ok.replace(
            "<Real/>",
            "<Enumeration declaredType=\"E\"><Item/></Enumeration>",
        );
        assert_eq!(misplaced_elements(&item).len(), 1);
    }
}
