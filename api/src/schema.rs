//! The JSON Schemas (draft 2020-12) of each request and response, derived from the types of
//! [`crate::eval`] and [`crate::dynamics`] (so that they cannot drift apart), as `cdts schema
//! eval|dynamics` prints them: `{"request": schema, "response": schema}`.

use schemars::schema_for;
use serde_json::{json, Value};

/// The batch interfaces that have a schema.
pub const NAMES: [&str; 2] = ["eval", "dynamics"];

/// `{"request": ..., "response": ...}` of the interface `name` (`"eval"` or `"dynamics"`).
pub fn of(name: &str) -> Result<Value, String> {
    let (request, response) = match name {
        "eval" => (schema_for!(crate::eval::Request), schema_for!(crate::eval::Response)),
        "dynamics" => (schema_for!(crate::dynamics::Request), schema_for!(crate::dynamics::Response)),
        other => return Err(format!("no schema named '{other}' (expected one of {})", NAMES.join(", "))),
    };
    Ok(json!({"request": request, "response": response}))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_refuse_unknown_fields_and_need_their_data() {
        let eval = of("eval").unwrap();
        assert_eq!(eval["request"]["additionalProperties"], json!(false));
        assert_eq!(eval["request"]["required"], json!(["configurations"]));
        let dynamics = of("dynamics").unwrap();
        assert_eq!(dynamics["request"]["required"], json!(["samples"]));
        assert!(of("view").is_err());
    }
}
