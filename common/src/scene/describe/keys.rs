//! The keys of one table of a scene file (a chapter's table, a shape, a material, a light), each
//! read where it is written.
//!
//! A table or a kind reads its keys by name (`keys.required("eta")`), and a later chapter's may
//! read an earlier chapter's keys first and then its own, as chapter 07's fuzzy mirror reads
//! chapter 03's mirror and then `fuzz`. Every value is read at its position in the file, so a
//! wrong value is reported at its line and column; a key that no reader asked for is reported at
//! its own.

use std::ops::Range;

use clap::ValueEnum;
use serde::de::DeserializeOwned;
use toml::Spanned;
use toml::de::{DeTable, DeValue, ValueDeserializer};

use crate::scene::by_name;

/// What is wrong with a scene file's text, and where: the byte range of the value or key at
/// fault (the whole file when there is none).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReadError {
    /// Where in the file's text.
    pub span: Option<Range<usize>>,
    /// What is wrong.
    pub message: String,
}

impl ReadError {
    /// The error `message` about the text at `span`.
    #[must_use]
    pub fn at(span: Range<usize>, message: String) -> Self {
        Self {
            span: Some(span),
            message,
        }
    }
}

impl From<toml::de::Error> for ReadError {
    fn from(e: toml::de::Error) -> Self {
        Self {
            span: e.span(),
            message: e.message().trim().to_owned(),
        }
    }
}

/// Reads the value `value` as a `T`, its errors at its position.
///
/// # Errors
/// The value's own error: a wrong type, a number out of range, an unknown key.
pub fn read_value<T: DeserializeOwned>(value: Spanned<DeValue<'_>>) -> Result<T, ReadError> {
    read_value_with(value, T::deserialize)
}

/// Reads the value `value` with `read` (say, [`by_name`]), its errors at its position.
///
/// # Errors
/// `read`'s error.
pub fn read_value_with<'i, T>(
    value: Spanned<DeValue<'i>>,
    read: impl FnOnce(ValueDeserializer<'i>) -> Result<T, toml::de::Error>,
) -> Result<T, ReadError> {
    let span = value.span();
    read(ValueDeserializer::from(value)).map_err(|e| {
        let mut e = ReadError::from(e);
        e.span.get_or_insert(span);
        e
    })
}

/// What a table of keys is, for messages.
#[derive(Debug, Clone, Copy)]
enum Subject {
    /// An item with a `type`: `a dielectric material`.
    Item {
        item: &'static str,
        kind: &'static str,
    },
    /// A chapter's table, which messages name by its path.
    Table,
}

/// The keys of one table of a scene file, read one by one.
#[derive(Debug)]
pub struct Keys<'i> {
    subject: Subject,
    span: Range<usize>,
    table: DeTable<'i>,
    asked: Vec<&'static str>,
}

impl<'i> Keys<'i> {
    /// The keys of `table`, the item at `span` of type `kind` (its `type` key already read);
    /// `item` says what it is (`shape`, `material`, `light`).
    #[must_use]
    pub fn new(
        item: &'static str,
        kind: &'static str,
        span: Range<usize>,
        table: DeTable<'i>,
    ) -> Self {
        Self::of(Subject::Item { item, kind }, span, table)
    }

    /// The keys of a chapter's table, at `span`.
    #[must_use]
    pub fn of_table(span: Range<usize>, table: DeTable<'i>) -> Self {
        Self::of(Subject::Table, span, table)
    }

    fn of(subject: Subject, span: Range<usize>, table: DeTable<'i>) -> Self {
        Self {
            subject,
            span,
            table,
            asked: Vec::new(),
        }
    }

    /// The item's `type` as the file writes it; empty for a chapter's table.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self.subject {
            Subject::Item { kind, .. } => kind,
            Subject::Table => "",
        }
    }

    /// The value of `key`, if the item has it.
    ///
    /// # Errors
    /// The value's own error, at its position.
    pub fn optional<T: DeserializeOwned>(
        &mut self,
        key: &'static str,
    ) -> Result<Option<T>, ReadError> {
        self.optional_with(key, read_value)
    }

    /// The value of `key`, a name of `T`'s as the command line writes it (`schlick`), if the
    /// item has it.
    ///
    /// # Errors
    /// A name that is not one of `T`'s, at its position.
    pub fn optional_by_name<T: ValueEnum>(
        &mut self,
        key: &'static str,
    ) -> Result<Option<T>, ReadError> {
        self.optional_with(key, |value| read_value_with(value, by_name))
    }

    /// The value of `key`, read by `read` (a table of its own, say), if the item has it.
    ///
    /// # Errors
    /// `read`'s error.
    pub fn optional_with<T>(
        &mut self,
        key: &'static str,
        read: impl FnOnce(Spanned<DeValue<'i>>) -> Result<T, ReadError>,
    ) -> Result<Option<T>, ReadError> {
        self.asked.push(key);
        self.table.remove(key).map(read).transpose()
    }

    /// The value of `key`, which an item of this type needs.
    ///
    /// # Errors
    /// The value's own error at its position, or the item's when it lacks the key.
    pub fn required<T: DeserializeOwned>(&mut self, key: &'static str) -> Result<T, ReadError> {
        self.required_with(key, read_value)
    }

    /// The value of `key`, a name of `T`'s as the command line writes it, which the item needs.
    ///
    /// # Errors
    /// A name that is not one of `T`'s at its position, or the item's when it lacks the key.
    pub fn required_by_name<T: ValueEnum>(&mut self, key: &'static str) -> Result<T, ReadError> {
        self.required_with(key, |value| read_value_with(value, by_name))
    }

    /// The value of `key`, read by `read`, which the item needs.
    ///
    /// # Errors
    /// `read`'s error, or the item's when it lacks the key.
    pub fn required_with<T>(
        &mut self,
        key: &'static str,
        read: impl FnOnce(Spanned<DeValue<'i>>) -> Result<T, ReadError>,
    ) -> Result<T, ReadError> {
        if let Some(value) = self.optional_with(key, read)? {
            return Ok(value);
        }
        let mut message = format!("{} needs the key `{key}`", self.described());
        if let Some(misspelt) = self.misspelling_of(key) {
            message = format!("{message} (and has no key `{misspelt}`)");
        }
        Err(self.error(message))
    }

    /// The key not read yet that is most likely `key` misspelt, if one is close (as clap
    /// suggests a subcommand); a key that a later reader asks for may be left in the table too.
    fn misspelling_of(&self, key: &str) -> Option<String> {
        self.table
            .iter()
            .map(|(other, _)| (strsim::jaro(key, other.get_ref()), other.get_ref()))
            .filter(|(likeness, _)| *likeness > 0.7)
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, other)| other.to_string())
    }

    /// The error `message` about the item as a whole, at its position.
    #[must_use]
    pub fn error(&self, message: String) -> ReadError {
        ReadError::at(self.span.clone(), message)
    }

    /// `a dielectric material`, `the table`: the table as messages name it.
    fn described(&self) -> String {
        match self.subject {
            Subject::Item { item, kind } => format!("a {kind} {item}"),
            // An error names the table's path before the message: `lens: the table …`.
            Subject::Table => "the table".to_owned(),
        }
    }

    /// Checks that every key was read.
    ///
    /// # Errors
    /// At the first key no reader asked for, with the keys a table of this kind has.
    pub fn finish(self) -> Result<(), ReadError> {
        let Some((key, _)) = self.table.iter().next() else {
            return Ok(());
        };
        let typed = matches!(self.subject, Subject::Item { .. });
        let keys: Vec<&str> = typed
            .then_some("type")
            .into_iter()
            .chain(self.asked.clone())
            .collect();
        let message = format!(
            "{} has no key `{}` (its keys: {})",
            self.described(),
            key.get_ref(),
            keys.join(", ")
        );
        Err(ReadError::at(key.span(), message))
    }
}
