//! The tables a chapter adds to the scene format (`[lens]`, `[shutter]`, `[[moving]]`, …), and
//! the set of them a loaded description holds, found by their type.

use std::any::Any;
use std::collections::BTreeMap;
use std::fmt;

use toml::Spanned;
use toml::de::DeValue;

use crate::scene::describe::{Keys, ReadError, read_list, read_table};

/// A top-level table of a scene file that a chapter adds: its name as the file writes it,
/// whether every file of the chapter must have it, and how its keys are read.
///
/// A list of them, written `[[NAME]]` once per item, is the table list `Vec<T>`.
pub trait Table: Clone + fmt::Debug + PartialEq + Send + Sync + 'static {
    /// The name as the file writes it: `lens` for `[lens]`, `moving` for `[[moving]]`.
    const NAME: &'static str;
    /// Whether a file without it is refused (`[camera]`, `[film]`).
    const REQUIRED: bool = false;

    /// Reads the table's keys; a key it does not ask for is refused after it returns. A later
    /// chapter's table may read an earlier one's keys first, then its own.
    ///
    /// # Errors
    /// A value's own error at its position, or a missing key.
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError>;
}

/// The tables a format reads: one [`Table`], a list of one (`Vec<T>`, written `[[NAME]]`), or a
/// tuple of lists (an earlier chapter's and the ones a chapter adds), so that a chapter names
/// only what it adds.
pub trait TableList {
    /// Every table's name, with whether it is required, in the order they are listed.
    fn names(names: &mut Vec<(&'static str, bool)>);

    /// Reads `value`, the value of the top-level key `key`, into `tables` when `key` names one
    /// of these tables; `false` when it names none.
    ///
    /// # Errors
    /// The table's own error, at its position.
    fn read(
        key: &str,
        value: &Spanned<DeValue<'_>>,
        tables: &mut Tables,
    ) -> Result<bool, ReadError>;

    /// Whether `table`, the table named `name` of another format's description, is one of
    /// these: the same name and the same type.
    fn accepts(name: &str, table: &dyn Any) -> bool;
}

impl<T: Table> TableList for T {
    fn names(names: &mut Vec<(&'static str, bool)>) {
        names.push((T::NAME, T::REQUIRED));
    }

    fn read(
        key: &str,
        value: &Spanned<DeValue<'_>>,
        tables: &mut Tables,
    ) -> Result<bool, ReadError> {
        if key != T::NAME {
            return Ok(false);
        }
        tables.set(read_table(T::NAME, value.clone(), T::read)?);
        Ok(true)
    }

    fn accepts(name: &str, table: &dyn Any) -> bool {
        name == T::NAME && table.is::<T>()
    }
}

impl<T: Table> TableList for Vec<T> {
    fn names(names: &mut Vec<(&'static str, bool)>) {
        names.push((T::NAME, false));
    }

    fn read(
        key: &str,
        value: &Spanned<DeValue<'_>>,
        tables: &mut Tables,
    ) -> Result<bool, ReadError> {
        if key != T::NAME {
            return Ok(false);
        }
        let items = read_list(T::NAME, value.clone(), |item| {
            read_table(T::NAME, item, T::read)
        })?;
        tables.set_list(items);
        Ok(true)
    }

    fn accepts(name: &str, table: &dyn Any) -> bool {
        name == T::NAME && table.is::<Self>()
    }
}

/// Lists of tables joined: `(Earlier, Added)`, `(Earlier, A, B)`.
macro_rules! table_tuple {
    ($($list:ident),+) => {
        impl<$($list: TableList),+> TableList for ($($list,)+) {
            fn names(names: &mut Vec<(&'static str, bool)>) {
                $($list::names(names);)+
            }

            fn read(
                key: &str,
                value: &Spanned<DeValue<'_>>,
                tables: &mut Tables,
            ) -> Result<bool, ReadError> {
                Ok($($list::read(key, value, tables)? ||)+ false)
            }

            fn accepts(name: &str, table: &dyn Any) -> bool {
                $($list::accepts(name, table) ||)+ false
            }
        }
    };
}

table_tuple!(L1, L2);
table_tuple!(L1, L2, L3);
table_tuple!(L1, L2, L3, L4);

/// A table's value behind the set's type erasure: cloned and compared as itself.
trait AnyTable: fmt::Debug + Send + Sync {
    fn as_any(&self) -> &dyn Any;
    fn clone_box(&self) -> Box<dyn AnyTable>;
    fn equals(&self, other: &dyn AnyTable) -> bool;
}

impl<T: Clone + fmt::Debug + PartialEq + Send + Sync + 'static> AnyTable for T {
    fn as_any(&self) -> &dyn Any {
        self
    }

    fn clone_box(&self) -> Box<dyn AnyTable> {
        Box::new(self.clone())
    }

    fn equals(&self, other: &dyn AnyTable) -> bool {
        other.as_any().downcast_ref::<T>() == Some(self)
    }
}

/// The tables a scene file gave, each found by its type: `tables.get::<LensDescription>()`.
///
/// Whatever chapter added a table, every later one reads it the same way, with no chain of the
/// chapters in between.
#[derive(Debug, Default)]
pub struct Tables(BTreeMap<&'static str, Box<dyn AnyTable>>);

impl Tables {
    /// The table `T`, if the file gave it.
    #[must_use]
    pub fn get<T: Table>(&self) -> Option<&T> {
        self.0.get(T::NAME)?.as_any().downcast_ref()
    }

    /// The required table `T`, which every parsed description has.
    ///
    /// # Panics
    /// When `T` is not required and the file did not give it: a mistake of the caller's, not of
    /// the file's.
    #[must_use]
    pub fn required<T: Table>(&self) -> &T {
        assert!(T::REQUIRED, "[{}] is an optional table", T::NAME);
        self.get()
            .unwrap_or_else(|| panic!("a parsed scene has its [{}]", T::NAME))
    }

    /// The tables of the list `[[T]]`; none if the file gave none.
    #[must_use]
    pub fn list<T: Table>(&self) -> &[T] {
        self.0
            .get(T::NAME)
            .and_then(|list| list.as_any().downcast_ref::<Vec<T>>())
            .map_or(&[], Vec::as_slice)
    }

    /// Sets the table `T`, replacing what the file gave: how a variant of a scene is made.
    pub fn set<T: Table>(&mut self, table: T) {
        self.0.insert(T::NAME, Box::new(table));
    }

    /// Sets the list `[[T]]` to `items`, replacing what the file gave.
    pub fn set_list<T: Table>(&mut self, items: Vec<T>) {
        self.0.insert(T::NAME, Box::new(items));
    }

    /// Removes the table or list `T`, if it is there: the variant without it.
    pub fn remove<T: Table>(&mut self) {
        self.0.remove(T::NAME);
    }

    /// Every table, by name.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &dyn Any)> {
        self.0.iter().map(|(name, table)| (*name, table.as_any()))
    }

    /// Whether the table named `name` is there.
    pub(super) fn has(&self, name: &str) -> bool {
        self.0.contains_key(name)
    }
}

impl Clone for Tables {
    fn clone(&self) -> Self {
        Self(self.0.iter().map(|(k, v)| (*k, v.clone_box())).collect())
    }
}

impl PartialEq for Tables {
    fn eq(&self, other: &Self) -> bool {
        self.0.len() == other.0.len()
            && self
                .0
                .iter()
                .all(|(k, v)| other.0.get(k).is_some_and(|w| v.equals(w.as_ref())))
    }
}
