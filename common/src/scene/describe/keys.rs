//! The keys of one material or light of a scene file, each read where it is written.
//!
//! A kind of material or light reads its keys by name (`keys.required("eta")`), and a later
//! chapter's kind may read an earlier kind's keys first and then its own, as chapter 07's fuzzy
//! mirror reads chapter 03's mirror and then `fuzz`. Every value is read at its position in the
//! file, so a wrong value is reported at its line and column; a key that no reader asked for is
//! reported at its own.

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

/// The keys of one item (a material or a light) of type `kind`, read one by one.
#[derive(Debug)]
pub struct Keys<'i> {
    item: &'static str,
    kind: &'static str,
    span: Range<usize>,
    table: DeTable<'i>,
    asked: Vec<&'static str>,
}

impl<'i> Keys<'i> {
    /// The keys of `table`, the item at `span` of type `kind` (its `type` key already read);
    /// `item` says what it is (`material`, `light`).
    #[must_use]
    pub fn new(
        item: &'static str,
        kind: &'static str,
        span: Range<usize>,
        table: DeTable<'i>,
    ) -> Self {
        Self {
            item,
            kind,
            span,
            table,
            asked: Vec::new(),
        }
    }

    /// The item's `type` as the file writes it.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        self.kind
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

    /// The value of `key`, read by `read`, if the item has it.
    fn optional_with<T>(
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
        if let Some(value) = self.optional(key)? {
            return Ok(value);
        }
        let mut message = format!("{} needs the key `{key}`", self.described());
        // A key of the wrong name is the likeliest reason: say which.
        if let Some((other, _)) = self.table.iter().next() {
            message = format!("{message} (and has no key `{}`)", other.get_ref());
        }
        Err(self.error(message))
    }

    /// The error `message` about the item as a whole, at its position.
    #[must_use]
    pub fn error(&self, message: String) -> ReadError {
        ReadError::at(self.span.clone(), message)
    }

    /// `a dielectric material`, `a disc light`: the item as messages name it.
    fn described(&self) -> String {
        format!("a {} {}", self.kind, self.item)
    }

    /// Checks that every key was read.
    ///
    /// # Errors
    /// At the first key no reader asked for, with the keys an item of this type has.
    pub fn finish(self) -> Result<(), ReadError> {
        match self.table.iter().next() {
            Some((key, _)) => Err(ReadError::at(
                key.span(),
                format!(
                    "{} has no key `{}` (its keys: type, {})",
                    self.described(),
                    key.get_ref(),
                    self.asked.join(", ")
                ),
            )),
            None => Ok(()),
        }
    }
}
