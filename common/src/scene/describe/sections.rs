//! The three forms a scene file's tables take, each read through [`Keys`]: a table of its own
//! (`[lens]`), an item with a `type` (`[materials.glass]`, a shape), and a list of tables
//! (`[[shapes]]`, `[[moving]]`). Writing a table in the wrong form (`[shapes]`, `[[lens]]`) is a
//! common slip; the error says how it is written.

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::keys::{Keys, ReadError};

/// What a value is, for messages: `integer`, `string "wide"`.
pub(crate) fn type_of(value: &DeValue<'_>) -> String {
    match value {
        DeValue::String(s) => format!("string {s:?}"),
        DeValue::Integer(i) => format!("integer `{}`", i.as_str()),
        DeValue::Float(x) => format!("floating point `{}`", x.as_str()),
        DeValue::Boolean(b) => format!("boolean `{b}`"),
        DeValue::Datetime(d) => format!("datetime `{d}`"),
        DeValue::Array(_) => "array".to_owned(),
        DeValue::Table(_) => "table".to_owned(),
    }
}

/// What is wrong with the list section `section` written as one table, `[section]`.
fn list_written_as_one_table(section: &str) -> String {
    format!(
        "`[{section}]` is one table, but `{section}` is a list: write each item under its own `[[{section}]]`"
    )
}

/// The chapter's table `[name]` at `value`, read from its keys by `read`; a key `read` does not
/// ask for is refused.
///
/// # Errors
/// A value that is not one table, `read`'s error, or a key it did not read.
pub fn read_table<'i, T>(
    name: &'static str,
    value: Spanned<DeValue<'i>>,
    read: impl FnOnce(&mut Keys<'i>) -> Result<T, ReadError>,
) -> Result<T, ReadError> {
    let span = value.span();
    let table = match value.into_inner() {
        DeValue::Table(table) => table,
        DeValue::Array(_) => {
            let message = format!(
                "`[[{name}]]` makes a list, but [{name}] is one table: write it once as `[{name}]`"
            );
            return Err(ReadError::at(span, message));
        }
        other => {
            let message = format!(
                "invalid type: {}, expected the [{name}] table",
                type_of(&other)
            );
            return Err(ReadError::at(span, message));
        }
    };
    let mut keys = Keys::of_table(span, table);
    let read = read(&mut keys)?;
    keys.finish()?;
    Ok(read)
}

/// The items of the list section `section` at `value`, each read by `read`.
///
/// # Errors
/// A section that is not a list of tables, or an item's own error.
pub fn read_list<'i, T>(
    section: &'static str,
    value: Spanned<DeValue<'i>>,
    read: impl FnMut(Spanned<DeValue<'i>>) -> Result<T, ReadError>,
) -> Result<Vec<T>, ReadError> {
    let span = value.span();
    match value.into_inner() {
        DeValue::Array(items) => items.into_iter().map(read).collect(),
        DeValue::Table(_) => Err(ReadError::at(span, list_written_as_one_table(section))),
        other => {
            let message = format!(
                "invalid type: {}, expected tables each written [[{section}]]",
                type_of(&other)
            );
            Err(ReadError::at(span, message))
        }
    }
}

/// An item at `value` (a `shape`, `material` or `light`, written as `written` says) whose `type`
/// is one of `names`, its keys read by `read` once the type is known; a key `read` does not ask
/// for is refused.
///
/// # Errors
/// An item that is not a table, a missing, mistyped or unknown `type`, `read`'s error, or a key
/// it did not read.
pub(crate) fn read_typed<'i, T>(
    item: &'static str,
    written: &str,
    names: &[&'static str],
    value: Spanned<DeValue<'i>>,
    read: impl FnOnce(&mut Keys<'i>) -> Result<T, ReadError>,
) -> Result<T, ReadError> {
    let span = value.span();
    let listed = || {
        let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
        quoted.join(", ")
    };
    let mut table: DeTable<'i> = match value.into_inner() {
        DeValue::Table(table) => table,
        other => {
            let message = format!(
                "invalid type: {}, expected a {item}: a table with a `type` and its keys, \
                 written {written}",
                type_of(&other)
            );
            return Err(ReadError::at(span, message));
        }
    };
    let Some(kind) = table.remove("type") else {
        let message = format!("a {item} needs the key `type`, one of {}", listed());
        return Err(ReadError::at(span, message));
    };
    let DeValue::String(written_kind) = kind.get_ref() else {
        let message = format!(
            "invalid type: {}, expected the {item} `type` as a string, one of {}",
            type_of(kind.get_ref()),
            listed()
        );
        return Err(ReadError::at(kind.span(), message));
    };
    let Some(&name) = names.iter().find(|n| **n == written_kind.as_ref()) else {
        let message = format!(
            "unknown {item} type `{written_kind}`, expected one of {}",
            listed()
        );
        return Err(ReadError::at(kind.span(), message));
    };
    let mut keys = Keys::new(item, name, span, table);
    let read = read(&mut keys)?;
    keys.finish()?;
    Ok(read)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section(text: &str) -> Spanned<DeValue<'_>> {
        let root = DeTable::parse(text).expect("valid TOML");
        let (_, value) = root.into_inner().into_iter().next().expect("one section");
        value
    }

    fn count(keys: &mut Keys<'_>) -> Result<u32, ReadError> {
        keys.required("n")
    }

    #[test]
    fn a_list_written_as_one_table_says_how_to_write_it() {
        let read = |text| read_list("shapes", section(text), |v| read_table("shapes", v, count));
        let e = read("[shapes]\nn = 1\n").unwrap_err();
        assert!(
            e.message
                .contains("write each item under its own `[[shapes]]`"),
            "{e:?}"
        );
        assert_eq!(
            read("[[shapes]]\nn = 1\n[[shapes]]\nn = 2\n"),
            Ok(vec![1, 2])
        );
    }

    #[test]
    fn a_table_written_as_a_list_says_how_to_write_it() {
        let e = read_table("lens", section("[[lens]]\nn = 1\n"), count).unwrap_err();
        assert!(e.message.contains("write it once as `[lens]`"), "{e:?}");
        let e = read_table("lens", section("[lens]\nn = 1\nm = 2\n"), count).unwrap_err();
        assert_eq!(e.message, "the table has no key `m` (its keys: n)");
    }
}
