//! What every accepted response must be: JSON without a `null` (serde_json writes NaN and
//! infinity as `null`, so this is the rule that an exit-0 response holds only finite numbers).

pub fn response(out: &[u8]) {
    // These panics are the fuzzer's oracle, not error handling: a response the program accepted
    // that is not UTF-8 JSON free of null is the bug the fuzz target exists to find.
    let text = std::str::from_utf8(out).expect("the response is UTF-8");
    let value: serde_json::Value = serde_json::from_str(text).expect("the response is one JSON document");
    assert!(!has_null(&value), "a null in an accepted response: {text}");
}

fn has_null(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Null => true,
        serde_json::Value::Array(a) => a.iter().any(has_null),
        serde_json::Value::Object(o) => o.values().any(has_null),
        _ => false,
    }
}
