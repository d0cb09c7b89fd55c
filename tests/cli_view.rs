//! `cdts view` and the pages `cdts experiments` writes: the page of a result file is the one the
//! experiment wrote beside it, self-contained (no external script or stylesheet), and a file
//! without a view is refused with a message.

mod common;

#[test]
fn the_page_of_a_result_is_the_one_experiments_wrote() {
    let dir = std::env::temp_dir().join(format!("cdts-view-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let out = common::cli::run(&["experiments", "--out", d, "reach-circle"], "");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let written = std::fs::read_to_string(dir.join("reach-circle.html")).unwrap();
    let again = dir.join("again.html");
    let out = common::cli::run(
        &["view", dir.join("reach-circle.json").to_str().unwrap(), "--out", again.to_str().unwrap()],
        "",
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert_eq!(std::fs::read_to_string(&again).unwrap(), written);
    // Self-contained: opens offline.
    for external in ["src=\"http", "href=\"http", "src='http", "<script src", "<link"] {
        assert!(!written.contains(external), "{external}");
    }
    assert!(written.contains("id=\"view-data\"") && written.contains("cdtsView"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_without_a_view_is_refused() {
    let dir = std::env::temp_dir().join(format!("cdts-view-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text, needle) in [
        ("plain.json", "{\"name\": \"x\"}", "has no \"view\""),
        ("broken.json", "{", "not a JSON result"),
        ("empty.json", "{\"view\": {\"title\": \"t\", \"scenes\": []}}", "no frames"),
        ("shape.json", "{\"view\": {\"title\": 3}}", "malformed"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = common::cli::run(&["view", path.to_str().unwrap()], "");
        assert_eq!(out.code, 1, "{name}");
        assert!(out.stderr.contains(needle), "{name}: {}", out.stderr);
        assert!(!dir.join(name.replace(".json", ".html")).exists(), "{name}: a page was written");
    }
    let out = common::cli::run(&["view", dir.join("missing.json").to_str().unwrap()], "");
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("cannot read"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A view of `frames` frames of one two-point arm, titled `title`, with `shape` in every frame.
fn result_with(title: &str, frames: usize, shape: serde_json::Value) -> String {
    let frames: Vec<serde_json::Value> = (0..frames)
        .map(|k| serde_json::json!({"at": k, "arms": [[[0, 0, 0], [0, 0, 0.5]]], "shapes": [shape]}))
        .collect();
    serde_json::json!({"name": "x", "view": {"title": title, "scenes": [
        {"name": title, "axis": "iteration", "frames": frames, "shapes": [],
         "markers": [{"at": 0, "label": title}]}]}})
    .to_string()
}

fn point() -> serde_json::Value {
    serde_json::json!({"kind": "point", "points": [[0.1, 0, 0]], "color": "red"})
}

#[test]
fn hostile_strings_reach_the_page_as_text() {
    let hostile = "</script><!--<script>{{DATA}}{{SCRIPT}}<img src=x onerror=alert(1)>&amp;";
    let out = common::cli::run(&["view", "-"], &result_with(hostile, 3, point()));
    assert_eq!(out.code, 0, "{}", out.stderr);
    let page = &out.stdout;
    assert_eq!(page.matches("<script").count(), 3, "only the page's own script elements");
    assert_eq!(page.matches("<img").count(), 0);
    assert_eq!(page.matches("window.cdtsView =").count(), 1, "the script is written once");
    // The data element holds the strings as they were, the title element their text.
    let data_at = page.find("id=\"view-data\">").unwrap() + 15;
    let data = &page[data_at..data_at + page[data_at..].find("</script>").unwrap()];
    let view: serde_json::Value = serde_json::from_str(data).unwrap();
    assert_eq!(view["title"], hostile);
    assert_eq!(view["scenes"][0]["markers"][0]["label"], hostile);
    assert!(page.contains("<title>&lt;/script&gt;&lt;!--&lt;script&gt;{{DATA}}{{SCRIPT}}&lt;img"));
}

#[test]
fn views_are_thinned_and_checked() {
    let out = common::cli::run(&["view", "-"], &result_with("many", 5000, point()));
    assert_eq!(out.code, 0, "{}", out.stderr);
    let data_at = out.stdout.find("id=\"view-data\">").unwrap() + 15;
    let data = &out.stdout[data_at..data_at + out.stdout[data_at..].find("</script>").unwrap()];
    let view: serde_json::Value = serde_json::from_str(data).unwrap();
    assert_eq!(view["scenes"][0]["frames"].as_array().unwrap().len(), 400);
    for (shape, needle) in [
        (serde_json::json!({"kind": "sphere", "points": [[0, 0, 0]], "radius": -1, "color": "red"}), "radius -1"),
        (serde_json::json!({"kind": "segment", "points": [[0, 0, 0]], "color": "red"}), "a segment with 1 points"),
        (serde_json::json!({"kind": "blob", "points": [[0, 0, 0]], "color": "red"}), "unknown shape kind"),
    ] {
        let out = common::cli::run(&["view", "-"], &result_with("t", 2, shape));
        assert_eq!(out.code, 1);
        assert!(out.stderr.contains(needle) && out.stderr.contains("frame 0, shape 0"), "{}", out.stderr);
        assert!(out.stdout.is_empty());
    }
    // Not an object, and too deep or endless input, refused at once.
    let out = common::cli::run(&["view", "/dev/zero"], "");
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("not a JSON result"), "{}", out.stderr);
}

#[test]
fn the_page_never_overwrites_its_result_and_stdin_goes_to_stdout() {
    let dir = std::env::temp_dir().join(format!("cdts-view-self-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = result_with("t", 2, point());
    let named_html = dir.join("r.html");
    std::fs::write(&named_html, &text).unwrap();
    let out = common::cli::run(&["view", named_html.to_str().unwrap()], "");
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("is the result itself"), "{}", out.stderr);
    assert_eq!(std::fs::read_to_string(&named_html).unwrap(), text, "the result was overwritten");
    // Standard input by name: the page goes to standard output, or to --out.
    let out = common::cli::run(&["view", "/dev/stdin"], &text);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.starts_with("<!DOCTYPE html>"));
    let page = dir.join("page.html");
    let out = common::cli::run(&["view", "-", "--out", page.to_str().unwrap()], &text);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(std::fs::read_to_string(&page).unwrap().starts_with("<!DOCTYPE html>"));
    // An output place that cannot be written is refused before anything is read.
    let out = common::cli::run(&["view", "-", "--out", dir.join("no/such/dir/p.html").to_str().unwrap()], &text);
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("is not a directory"), "{}", out.stderr);
    let _ = std::fs::remove_dir_all(&dir);
}
