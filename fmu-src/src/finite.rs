//! [`first_non_finite`]: the first `f32`/`f64` in a serialisable value that is NaN or
//! infinite, with its path (`sim.y[3]`). A model's [`crate::FmuModel::check_restored`]
//! uses it to refuse a forged state whose internal numbers are not finite, without
//! listing its fields by hand (a field added later is covered too).
use serde::ser::{self, Serialize};
use std::fmt;

/// The path and value of the first non-finite float in `value`, in serialisation order.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<(String, f64)> {
    first_non_finite_skipping(value, &[])
}

/// As [`first_non_finite`], not looking inside the fields at the paths in `skip`
/// (`"sim.settings"`): parts that may hold infinities by design and are checked
/// otherwise (for example, compared with what the parameters rebuild).
pub fn first_non_finite_skipping<T: Serialize + ?Sized>(
    value: &T,
    skip: &[&str],
) -> Option<(String, f64)> {
    let mut w = Walker {
        path: Vec::new(),
        found: None,
        skip_depth: skip.iter().map(|p| p.split('.').count()).max().unwrap_or(0),
        skip: skip.to_vec(),
    };
    // The walker's only error is "found one"; any other outcome means all finite.
    let _ = value.serialize(&mut w);
    w.found
}

/// One step of a path: a field name or an element index.
#[derive(Clone, Copy)]
enum Seg {
    Field(&'static str),
    Index(usize),
}

struct Walker<'s> {
    path: Vec<Seg>,
    found: Option<(String, f64)>,
    skip: Vec<&'s str>,
    /// The deepest skipped path (in fields); deeper paths are never compared.
    skip_depth: usize,
}

impl<'s> Walker<'s> {
    fn compound(&mut self) -> Compound<'_, 's> {
        Compound { w: self, index: 0 }
    }

    fn path(&self) -> String {
        let mut s = String::new();
        for p in &self.path {
            match p {
                Seg::Index(i) => s.push_str(&format!("[{i}]")),
                Seg::Field(f) => {
                    if !s.is_empty() {
                        s.push('.');
                    }
                    s.push_str(f);
                }
            }
        }
        if s.is_empty() {
            s.push_str("(value)");
        }
        s
    }
    fn float(&mut self, x: f64) -> Result<(), Found> {
        if x.is_finite() {
            Ok(())
        } else {
            self.found = Some((self.path(), x));
            Err(Found)
        }
    }
    fn nested<T: Serialize + ?Sized>(&mut self, key: Seg, v: &T) -> Result<(), Found> {
        self.path.push(key);
        if matches!(key, Seg::Field(_))
            && self.path.len() <= self.skip_depth
            && self.skip.contains(&self.path().as_str())
        {
            self.path.pop();
            return Ok(());
        }
        let r = v.serialize(&mut *self);
        self.path.pop();
        r
    }
}

/// Stops the walk at the first non-finite float.
#[derive(Debug)]
struct Found;

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a non-finite float")
    }
}
impl std::error::Error for Found {}
impl ser::Error for Found {
    fn custom<T: fmt::Display>(_msg: T) -> Self {
        Found
    }
}

/// Sequences, tuples, maps and structs: count elements for the path.
struct Compound<'a, 's> {
    w: &'a mut Walker<'s>,
    index: usize,
}

impl Compound<'_, '_> {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
        let k = Seg::Index(self.index);
        self.index += 1;
        self.w.nested(k, v)
    }
}

macro_rules! ignore {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _v: $t) -> Result<(), Found> { Ok(()) })*
    };
}

impl<'a, 's> ser::Serializer for &'a mut Walker<'s> {
    type Ok = ();
    type Error = Found;
    type SerializeSeq = Compound<'a, 's>;
    type SerializeTuple = Compound<'a, 's>;
    type SerializeTupleStruct = Compound<'a, 's>;
    type SerializeTupleVariant = Compound<'a, 's>;
    type SerializeMap = Compound<'a, 's>;
    type SerializeStruct = Compound<'a, 's>;
    type SerializeStructVariant = Compound<'a, 's>;

    ignore!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_f32(self, v: f32) -> Result<(), Found> {
        self.float(v as f64)
    }
    fn serialize_f64(self, v: f64) -> Result<(), Found> {
        self.float(v)
    }
    fn serialize_none(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Found> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_variant(
        self,
        _n: &'static str,
        _i: u32,
        _v: &'static str,
    ) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        v: &T,
    ) -> Result<(), Found> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _n: &'static str,
        _i: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Found> {
        self.nested(Seg::Field(variant), v)
    }
    fn serialize_seq(self, _len: Option<usize>) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple(self, _len: usize) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple_struct(
        self,
        _n: &'static str,
        _len: usize,
    ) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple_variant(
        self,
        _n: &'static str,
        _i: u32,
        _v: &'static str,
        _len: usize,
    ) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_struct(self, _n: &'static str, _len: usize) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
    fn serialize_struct_variant(
        self,
        _n: &'static str,
        _i: u32,
        _v: &'static str,
        _len: usize,
    ) -> Result<Compound<'a, 's>, Found> {
        Ok(self.compound())
    }
}

/// The compound serialisers: elements are walked under their index, fields under
/// their name; `end` has nothing to do.
macro_rules! by_index {
    ($($trait:ident::$method:ident),*) => {$(
        impl ser::$trait for Compound<'_, '_> {
            type Ok = ();
            type Error = Found;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
                self.element(v)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}
macro_rules! by_name {
    ($($trait:ident),*) => {$(
        impl ser::$trait for Compound<'_, '_> {
            type Ok = ();
            type Error = Found;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                key: &'static str,
                v: &T,
            ) -> Result<(), Found> {
                self.w.nested(Seg::Field(key), v)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}
by_index!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);
by_name!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for Compound<'_, '_> {
    type Ok = ();
    type Error = Found;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), Found> {
        k.serialize(&mut *self.w)
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Found> {
        self.element(v)
    }
    fn end(self) -> Result<(), Found> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::first_non_finite;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Inner {
        a: f64,
        v: Vec<f64>,
    }
    #[derive(Serialize)]
    struct Outer {
        n: i32,
        name: String,
        inner: Option<Inner>,
        pair: (f32, f64),
    }

    fn outer() -> Outer {
        Outer {
            n: 3,
            name: "x".into(),
            inner: Some(Inner {
                a: 1.0,
                v: vec![0.0, 2.0, -1e300],
            }),
            pair: (1.5, 2.5),
        }
    }

    #[test]
    fn all_finite_is_none() {
        assert_eq!(first_non_finite(&outer()), None);
        assert_eq!(first_non_finite(&f64::MAX), None);
    }

    #[test]
    fn the_first_non_finite_float_is_found_with_its_path() {
        let mut o = outer();
        o.inner.as_mut().unwrap().v[1] = f64::NAN;
        let (path, x) = first_non_finite(&o).unwrap();
        assert_eq!(path, "inner.v[1]");
        assert!(x.is_nan());
        let mut o = outer();
        o.pair.0 = f32::NEG_INFINITY;
        assert_eq!(
            first_non_finite(&o),
            Some(("pair[0]".to_string(), f64::NEG_INFINITY))
        );
        assert_eq!(
            super::first_non_finite_skipping(&o, &["pair"]),
            None,
            "a skipped field is not looked into"
        );
        assert_eq!(
            first_non_finite(&f64::INFINITY),
            Some(("(value)".to_string(), f64::INFINITY))
        );
        let mut o = outer();
        o.inner.as_mut().unwrap().a = f64::NAN;
        assert_eq!(
            super::first_non_finite_skipping(&o, &["pair"]).map(|f| f.0),
            Some("inner.a".to_string()),
            "only the skipped field is skipped"
        );
    }

    #[derive(Serialize)]
    struct Metres(f64);
    #[derive(Serialize)]
    enum Reading {
        Missing,
        Value(f64),
        Range { lo: f64, hi: f64 },
    }
    /// A map whose keys and values are floats.
    struct Table(Vec<(f64, f64)>);
    impl Serialize for Table {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            s.collect_map(self.0.iter().copied())
        }
    }

    #[test]
    fn newtypes_enum_variants_and_maps_are_looked_into() {
        assert_eq!(first_non_finite(&Metres(1.0)), None);
        assert_eq!(
            first_non_finite(&Metres(f64::NAN)).map(|f| f.0),
            Some("(value)".into())
        );
        assert_eq!(first_non_finite(&Reading::Missing), None);
        assert_eq!(
            first_non_finite(&Reading::Value(f64::INFINITY)).map(|f| f.0),
            Some("Value".into())
        );
        let r = Reading::Range {
            lo: 0.0,
            hi: f64::NAN,
        };
        assert_eq!(first_non_finite(&r).map(|f| f.0), Some("hi".into()));
        assert_eq!(first_non_finite(&Table(vec![(1.0, 2.0), (3.0, 4.0)])), None);
        assert!(
            first_non_finite(&Table(vec![(1.0, 2.0), (3.0, f64::NAN)])).is_some(),
            "a value"
        );
        assert!(
            first_non_finite(&Table(vec![(1.0, 2.0), (f64::NAN, 4.0)])).is_some(),
            "a key"
        );
    }
}
