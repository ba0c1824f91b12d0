//! What #[derive(Parameters)] refuses at compile time, with the message it gives (the
//! expected compiler output is in tests/ui/*.stderr; regenerate with TRYBUILD=overwrite and
//! review the diff).
#[test]
fn mistakes_are_compile_errors() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
