//! `cdts schema`: the schema the program prints is the API's, and a response of the book's
//! example request has the fields its response schema names (the requests are validated against
//! the request schemas in `python/tests/test_schema.py`).

mod common;

use serde_json::Value;

#[test]
fn the_printed_schema_is_the_apis_and_responses_have_its_fields() {
    for name in ["eval", "dynamics"] {
        let out = common::cli::run(&["schema", name], "");
        assert_eq!(out.code, 0, "{}", out.stderr);
        let printed: Value = serde_json::from_str(&out.stdout).unwrap();
        assert_eq!(printed, cdts::schema::of(name).unwrap());
    }
    let request = r#"{"algebra": "dq", "configurations": [[0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0, -0.785, 0, -2.356, 0, 1.571, 0.785]]}"#;
    let out = common::cli::run(&["eval"], request);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let response: Value = serde_json::from_str(&out.stdout).unwrap();
    let schema = &cdts::schema::of("eval").unwrap()["response"];
    let properties = schema["properties"].as_object().unwrap();
    for key in response.as_object().unwrap().keys() {
        assert!(properties.contains_key(key), "{key} is not in the response schema");
    }
    for key in schema["required"].as_array().unwrap() {
        assert!(response.get(key.as_str().unwrap()).is_some(), "{key} is required and missing");
    }
    let out = common::cli::run(&["schema", "view"], "");
    assert_eq!(out.code, 2, "{}", out.stderr);
}
