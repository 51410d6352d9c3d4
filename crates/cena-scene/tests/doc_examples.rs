//! Every ```xml example in docs/scene-format.md loads with no error and no
//! warning, so the documentation cannot drift from the loader.

#[test]
fn every_doc_example_loads_cleanly() {
    let path = cena_testkit::workspace_root().join("docs/scene-format.md");
    let doc = std::fs::read_to_string(&path).expect("docs/scene-format.md");
    let mut examples = Vec::new();
    let mut current: Option<(usize, String)> = None;
    for (i, line) in doc.lines().enumerate() {
        match (&mut current, line.trim_start()) {
            (None, "```xml") => current = Some((i + 1, String::new())),
            (Some(_), "```") => examples.extend(current.take()),
            (Some((_, text)), _) => {
                text.push_str(line);
                text.push('\n');
            }
            _ => {}
        }
    }
    assert!(
        examples.len() >= 8,
        "expected the doc's examples, found {}",
        examples.len()
    );
    for (line, xml) in &examples {
        // As if the example sat next to the test scenes, so includes resolve.
        let at = cena_testkit::workspace_root().join("scenes/tests/2021/doc-example.xml");
        let opts = cena_scene::LoadOptions { check_files: false };
        let scene = cena_scene::load_str_with(xml, &at, &opts)
            .unwrap_or_else(|e| panic!("the example at docs/scene-format.md:{line} fails: {e}"));
        assert!(
            scene.warnings.is_empty(),
            "the example at docs/scene-format.md:{line} warns: {:#?}",
            scene.warnings
        );
        assert!(
            !scene.world_transforms(1.0).is_empty(),
            "example at line {line} draws nothing"
        );
    }
}
