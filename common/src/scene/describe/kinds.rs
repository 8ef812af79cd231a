//! The kinds of material and light a chapter adds (`type = "dielectric"`), and a material or
//! light of any kind as a loaded scene holds it.
//!
//! A kind is a plain struct of its keys that says its `type` name, how it reads its keys and
//! what it builds; a chapter lists the kinds it adds beside the earlier chapter's list,
//! `(<MotionBlur as SceneFormat>::Materials, DielectricDescription)`, and names no kind it does
//! not add. A kind listed later takes the place of an earlier one of the same name: chapter 07's
//! `mirror`, which reads chapter 03's keys and a `fuzz`, replaces chapter 03's.

use std::any::Any;
use std::fmt;
use std::path::Path;

use toml::Spanned;
use toml::de::DeValue;

use super::Refusal;
use super::keys::{Keys, ReadError};
use super::sections::read_typed;

/// A material or light as a scene file describes it: what it builds, and its `type` for
/// messages. Every kind a file can name is a [`ReadKind`]; a chapter may build items of other
/// kinds itself (chapter 08's emitter, the surface of an area light).
pub trait Kind: Clone + fmt::Debug + PartialEq + Send + Sync + 'static {
    /// The `type` as the file writes it and messages name it: `dielectric`, `point`.
    const NAME: &'static str;
    /// What it builds: the material or light of its chapter.
    type Built;

    /// The `type` of this item: [`Self::NAME`], unless the kind has several names.
    fn name(&self) -> &'static str {
        Self::NAME
    }

    /// The material or light; paths it names (a mesh) are relative to `scene_file`.
    ///
    /// # Errors
    /// The constructor's refusal, and the key at fault if one is.
    fn build(&self, scene_file: &Path) -> Result<Self::Built, Refusal>;
}

/// A kind that a scene file names by its `type` and describes by its keys.
pub trait ReadKind: Kind {
    /// The `type` names it reads: its name, or several (chapter 08's area light reads one per
    /// shape, and tells them apart by [`Keys::kind`]).
    const NAMES: &'static [&'static str] = &[Self::NAME];

    /// Reads the item's keys; a key it does not ask for is refused after it returns.
    ///
    /// # Errors
    /// A value's own error at its position, or a missing key.
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError>;
}

/// The kinds a format reads: one [`ReadKind`], or a tuple of lists (the earlier chapter's, and
/// the kinds a chapter adds), each building a `B`.
pub trait KindList<B> {
    /// Every kind's name, in the order listed.
    fn names(names: &mut Vec<&'static str>);

    /// Reads an item of type `name`; `None` when no kind of the list has that name. A kind
    /// listed later is tried first.
    fn read(name: &str, keys: &mut Keys<'_>) -> Option<Result<Described<B>, ReadError>>;

    /// `item`, the description of another format's item, as one of this list's kinds; `None`
    /// when its kind is not among them.
    fn adopt(item: &dyn Any) -> Option<Described<B>>;
}

impl<B: From<K::Built> + 'static, K: ReadKind> KindList<B> for K {
    fn names(names: &mut Vec<&'static str>) {
        names.extend(K::NAMES);
    }

    fn read(name: &str, keys: &mut Keys<'_>) -> Option<Result<Described<B>, ReadError>> {
        K::NAMES
            .contains(&name)
            .then(|| K::read(keys).map(Described::new))
    }

    fn adopt(item: &dyn Any) -> Option<Described<B>> {
        item.downcast_ref::<K>().cloned().map(Described::new)
    }
}

/// Lists of kinds joined: `(Earlier, Added)`, `(Earlier, A, B)`; the last is tried first.
macro_rules! kind_tuple {
    ($($list:ident),+; $($reversed:ident),+) => {
        impl<B, $($list: KindList<B>),+> KindList<B> for ($($list,)+) {
            fn names(names: &mut Vec<&'static str>) {
                $($list::names(names);)+
            }

            fn read(name: &str, keys: &mut Keys<'_>) -> Option<Result<Described<B>, ReadError>> {
                None$(.or_else(|| $reversed::read(name, keys)))+
            }

            fn adopt(item: &dyn Any) -> Option<Described<B>> {
                None$(.or_else(|| $reversed::adopt(item)))+
            }
        }
    };
}

kind_tuple!(L1, L2; L2, L1);
kind_tuple!(L1, L2, L3; L3, L2, L1);
kind_tuple!(L1, L2, L3, L4; L4, L3, L2, L1);

/// A kind behind [`Described`]'s type erasure, building a `B`.
trait AnyKind<B>: fmt::Debug + Send + Sync {
    fn name(&self) -> &'static str;
    fn build(&self, scene_file: &Path) -> Result<B, Refusal>;
    fn as_any(&self) -> &dyn Any;
    fn as_any_mut(&mut self) -> &mut dyn Any;
    fn clone_box(&self) -> Box<dyn AnyKind<B>>;
    fn equals(&self, other: &dyn Any) -> bool;
}

impl<B: From<K::Built>, K: Kind> AnyKind<B> for K {
    fn name(&self) -> &'static str {
        Kind::name(self)
    }

    fn build(&self, scene_file: &Path) -> Result<B, Refusal> {
        Kind::build(self, scene_file).map(B::from)
    }

    fn as_any(&self) -> &dyn Any {
        self
    }

    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }

    fn clone_box(&self) -> Box<dyn AnyKind<B>> {
        Box::new(self.clone())
    }

    fn equals(&self, other: &dyn Any) -> bool {
        other.downcast_ref::<K>() == Some(self)
    }
}

/// A material or light of any kind that builds a `B` (its chapter's material or light), as a
/// loaded scene holds it: `Described::new(DielectricDescription { eta: 1.5, .. })`, read back
/// with `described.get::<DielectricDescription>()`.
pub struct Described<B>(Box<dyn AnyKind<B>>);

impl<B> Described<B> {
    /// The item `kind`.
    #[must_use]
    pub fn new<K: Kind>(kind: K) -> Self
    where
        B: From<K::Built>,
    {
        Self(Box::new(kind))
    }

    /// The `type` as messages name it.
    #[must_use]
    pub fn name(&self) -> &'static str {
        self.0.name()
    }

    /// The item, if it is of kind `K`.
    #[must_use]
    pub fn get<K: Kind>(&self) -> Option<&K> {
        self.0.as_any().downcast_ref()
    }

    /// The item, if it is of kind `K`, to change.
    pub fn get_mut<K: Kind>(&mut self) -> Option<&mut K> {
        self.0.as_any_mut().downcast_mut()
    }

    /// The item as any value: what [`KindList::adopt`] reads.
    #[must_use]
    pub fn as_any(&self) -> &dyn Any {
        self.0.as_any()
    }

    /// The material or light (see [`Kind::build`]).
    ///
    /// # Errors
    /// As [`Kind::build`].
    pub fn build(&self, scene_file: &Path) -> Result<B, Refusal> {
        self.0.build(scene_file)
    }
}

impl<B> Clone for Described<B> {
    fn clone(&self) -> Self {
        Self(self.0.clone_box())
    }
}

impl<B> fmt::Debug for Described<B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl<B> PartialEq for Described<B> {
    fn eq(&self, other: &Self) -> bool {
        self.0.equals(other.as_any())
    }
}

/// One material or light (`item`, written `written`) of one of the kinds of `L`: its `type`,
/// then that kind's keys.
///
/// # Errors
/// An item that is not a table, a missing, mistyped or unknown `type`, or the kind's own error.
pub(crate) fn read_item<L: KindList<B>, B>(
    item: &'static str,
    written: &str,
    value: Spanned<DeValue<'_>>,
) -> Result<Described<B>, ReadError> {
    let mut names = Vec::new();
    L::names(&mut names);
    // A later kind of an earlier one's name is listed once.
    let mut unique: Vec<&'static str> = Vec::new();
    for name in names {
        if !unique.contains(&name) {
            unique.push(name);
        }
    }
    read_typed(item, written, &unique, value, |keys| {
        let kind = keys.kind();
        L::read(kind, keys)
            .unwrap_or_else(|| Err(keys.error(format!("unknown {item} type `{kind}`"))))
    })
}
