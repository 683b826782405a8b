//! Parameter records: the plain serde structs that validated types (a rigid
//! body, each force model) are built from and give back, the conversions
//! between the two, and the field names of a record, read from its
//! `Deserialize` implementation (what help texts and the Python classes list
//! as a model's parameters, so that they are never written out again).

/// Implements `TryFrom<$params> for $model` by `$validate` (which checks
/// every field, naming the one at fault) and `From<$model> for $params` by
/// `$record`: a validated type and its parameter record.
macro_rules! parameter_record {
    ($model:ty, $params:ty, validate |$p:ident| $validate:expr, record |$m:ident| $record:expr $(,)?) => {
        impl TryFrom<$params> for $model {
            type Error = $crate::error::Error;
            fn try_from($p: $params) -> $crate::error::Result<Self> {
                $validate
            }
        }

        impl From<$model> for $params {
            fn from($m: $model) -> Self {
                $record
            }
        }
    };
}
pub(crate) use parameter_record;

use serde::de::{self, Deserialize, Visitor};

/// The field names of the struct `T` (in declaration order), or none when
/// `T` does not deserialize as a struct.
pub(crate) fn fields<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    let mut found: &'static [&'static str] = &[];
    let _ = T::deserialize(FieldNames { found: &mut found });
    found
}

/// A deserializer that only records the `fields` it is asked for.
struct FieldNames<'a> {
    found: &'a mut &'static [&'static str],
}

/// The error that ends the recording (never shown).
#[derive(Debug)]
struct Recorded;

impl std::fmt::Display for Recorded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("field names recorded")
    }
}
impl std::error::Error for Recorded {}
impl de::Error for Recorded {
    fn custom<M: std::fmt::Display>(_msg: M) -> Self {
        Self
    }
}

impl<'de> de::Deserializer<'de> for FieldNames<'_> {
    type Error = Recorded;

    fn deserialize_any<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, Recorded> {
        Err(Recorded)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _visitor: V,
    ) -> Result<V::Value, Recorded> {
        *self.found = fields;
        Err(Recorded)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map enum identifier ignored_any
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize)]
    #[allow(dead_code)]
    struct Two {
        alpha: f64,
        #[serde(default)]
        beta_deg: Option<f64>,
    }

    #[test]
    fn reads_the_fields_of_a_struct_in_order() {
        assert_eq!(fields::<Two>(), ["alpha", "beta_deg"]);
        assert!(fields::<f64>().is_empty());
    }
}
