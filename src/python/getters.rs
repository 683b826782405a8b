//! `getters!`: the read-only Python attributes that hand out a wrapped
//! kernel value as it is, written once instead of one four-line
//! `#[getter]` each.
//!
//! `getters! { PyType: field; name: T = "doc", other(): T = "doc" }` gives
//! `name` as `self.field.name` and `other` as `self.field.other()`. (The
//! wrapped value is named by its field, not by an expression of `self`: a
//! macro's `self` is not the method's.)

macro_rules! getters {
    ($ty:ty: $via:tt; $($name:ident $(($($arg:tt)*))?: $t:ty = $doc:literal),* $(,)?) => {
        #[pyo3::pymethods]
        impl $ty {$(
            #[doc = $doc]
            #[getter]
            fn $name(&self) -> $t {
                self.$via.$name $(($($arg)*))?
            }
        )*}
    };
}
pub(crate) use getters;
