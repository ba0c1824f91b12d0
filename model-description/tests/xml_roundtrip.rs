//! Writing and reading back: the fixture (a description written by the packager) read,
//! written and read again is the same document, and byte-identical to the file; base
//! units list only their non-zero exponents; lookups by name give the 1-based index
//! ModelStructure uses; a document that does not parse says so.
use model_description::ModelDescription;

const VALID: &str = include_str!("fixtures/valid.xml");

#[test]
fn a_written_description_reads_back_and_writes_the_same_bytes() {
    let md = ModelDescription::from_xml(VALID).unwrap();
    let text = md.to_xml().unwrap();
    assert_eq!(text, VALID, "the packager's file is what to_xml writes");
    assert_eq!(ModelDescription::from_xml(&text).unwrap(), md);
    // N = kg·m·s⁻²: only the non-zero exponents are written
    assert!(
        text.contains(r#"<BaseUnit kg="1" m="1" s="-2"/>"#),
        "{text}"
    );
    assert!(!text.contains(r#"rad="0""#));
}

#[test]
fn variables_are_found_by_name_with_their_one_based_index() {
    let md = ModelDescription::from_xml(VALID).unwrap();
    let (i, v) = md.variable("damping").unwrap();
    assert_eq!((i, v.value_reference), (3, 3));
    let (i, v) = md.variable("F_contact.x").unwrap();
    assert_eq!((i, v.value_reference), (11, 20));
    assert!(md.variable("nope").is_none());
}

#[test]
fn a_broken_document_is_refused_with_a_message() {
    let e = ModelDescription::from_xml("<fmiModelDescription").unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cannot read modelDescription.xml: "),
        "{e}"
    );
}
