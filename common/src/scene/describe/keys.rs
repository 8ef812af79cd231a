//! The keys of a tagged item, read as one flat table and then checked against its `type`.
//!
//! Serde's internally tagged enums buffer the table before they look at it, and the buffer has
//! lost the positions: a wrong type or a misspelt key would be reported at the start of the
//! item. Reading every key an item of any type may have into one flat struct of `Option`s keeps
//! each key's position; the checks here then say which keys the item's type needs and allows.

/// The value of the key `key` that an item of type `kind` needs.
///
/// # Errors
/// A message naming the missing key.
pub(super) fn required<T>(kind: &str, key: &str, value: Option<T>) -> Result<T, String> {
    value.ok_or_else(|| format!("a {kind} needs the key `{key}`"))
}

/// `Ok` when every present key of `present` (key, whether given) is one of `allowed`.
///
/// # Errors
/// A message naming the first key that an item of type `kind` does not have, with its keys.
pub(super) fn only(kind: &str, allowed: &[&str], present: &[(&str, bool)]) -> Result<(), String> {
    match present
        .iter()
        .find(|(key, given)| *given && !allowed.contains(key))
    {
        Some((key, _)) => Err(format!(
            "a {kind} has no key `{key}` (its keys: type, {})",
            allowed.join(", ")
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_or_foreign_key_is_named() {
        assert_eq!(required("sphere", "radius", Some(1.0)), Ok(1.0));
        let e = required::<f32>("sphere", "radius", None).unwrap_err();
        assert_eq!(e, "a sphere needs the key `radius`");
        let present = [("radius", true), ("normal", true), ("point", false)];
        let e = only("sphere", &["centre", "radius"], &present).unwrap_err();
        assert!(e.starts_with("a sphere has no key `normal`"), "{e}");
        assert!(only("disc", &["normal", "radius"], &present).is_ok());
    }
}
