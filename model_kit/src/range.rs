//! Valid ranges of variables: part of the variables-table mechanics. A variable's range is
//! declared once, in its table entry; the FMU's setters check it (out of range is an
//! error, suspicious a warning), its model description declares it as `min`/`max`, and
//! the documentation shows it. A model's own code (its input files, its command line)
//! checks values with the same [`Range::check`], so that every refusal reads the same.

/// A value type a range can bound (numbers; the other FMI types only for uniformity).
pub trait Bounded: Clone + PartialOrd {
    /// Whether messages print the variable's unit after the value.
    const HAS_UNIT: bool;
    /// The value as messages, tables and `modelDescription.xml` show it.
    fn show(&self) -> String;
}

impl Bounded for f64 {
    const HAS_UNIT: bool = true;
    /// Plain notation from 1e-3 to 1e6, else scientific (`1e-6`, `2.07e11`).
    fn show(&self) -> String {
        let a = self.abs();
        if a == 0.0 || (1e-3..1e6).contains(&a) || !a.is_finite() {
            format!("{self}")
        } else {
            format!("{self:e}")
        }
    }
}

impl Bounded for i32 {
    const HAS_UNIT: bool = false;
    fn show(&self) -> String {
        self.to_string()
    }
}

impl Bounded for u32 {
    const HAS_UNIT: bool = false;
    fn show(&self) -> String {
        self.to_string()
    }
}

impl Bounded for &str {
    const HAS_UNIT: bool = false;
    fn show(&self) -> String {
        self.to_string()
    }
}

impl Bounded for bool {
    const HAS_UNIT: bool = false;
    fn show(&self) -> String {
        self.to_string()
    }
}

impl Bounded for String {
    const HAS_UNIT: bool = false;
    fn show(&self) -> String {
        self.clone()
    }
}

/// The closed interval `[min, max]` of legal values (FMI `min`/`max` are inclusive), and
/// optionally thresholds beyond which a legal value is suspicious: it runs, with a warning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range<T: 'static> {
    /// Smallest legal value.
    pub min: T,
    /// Largest legal value.
    pub max: T,
    /// Values above this are legal but suspicious; the text says why.
    pub suspicious_above: Option<(T, &'static str)>,
    /// Values below this are legal but suspicious; the text says why.
    pub suspicious_below: Option<(T, &'static str)>,
}

impl<T: Bounded + Copy> Range<T> {
    /// All values from `min` to `max`, none suspicious.
    pub const fn new(min: T, max: T) -> Self {
        Range {
            min,
            max,
            suspicious_above: None,
            suspicious_below: None,
        }
    }

    /// The same range, with values above `limit` run with a warning saying `why`.
    pub const fn suspicious_above(self, limit: T, why: &'static str) -> Self {
        Range {
            suspicious_above: Some((limit, why)),
            ..self
        }
    }

    /// The same range, with values below `limit` run with a warning saying `why`.
    pub const fn suspicious_below(self, limit: T, why: &'static str) -> Self {
        Range {
            suspicious_below: Some((limit, why)),
            ..self
        }
    }
}

impl<T: Bounded> Range<T> {
    /// The range as documentation and messages show it: `[0.1, 100] m`.
    pub fn describe(&self, unit: &str) -> String {
        format!(
            "[{}, {}]{}",
            self.min.show(),
            self.max.show(),
            suffix::<T>(unit)
        )
    }

    /// Checks `value` of the variable `name` (unit `unit`): `Err` with the message when it
    /// is outside the range (NaN is outside every range), `Ok(Some(warning))` when it is
    /// legal but suspicious, `Ok(None)` otherwise.
    pub fn check(&self, name: &str, value: &T, unit: &str) -> Result<Option<String>, String> {
        let unit_suffix = suffix::<T>(unit);
        let shown = format!("{name} = {}{unit_suffix}", value.show());
        if !(self.min <= *value && *value <= self.max) {
            return Err(format!(
                "{shown}: outside the valid range {}",
                self.describe(unit)
            ));
        }
        let above = self
            .suspicious_above
            .as_ref()
            .filter(|(limit, _)| value > limit)
            .map(|(limit, why)| ("above", limit, why));
        let below = self
            .suspicious_below
            .as_ref()
            .filter(|(limit, _)| value < limit)
            .map(|(limit, why)| ("below", limit, why));
        Ok(above.or(below).map(|(side, limit, why)| {
            format!(
                "{shown}: legal but {side} {}{unit_suffix}, which is suspicious: {why}; the model runs with it",
                limit.show()
            )
        }))
    }
}

fn suffix<T: Bounded>(unit: &str) -> String {
    if T::HAS_UNIT && !unit.is_empty() && unit != "1" {
        format!(" {unit}")
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use super::Range;

    #[test]
    fn inside_outside_suspicious_and_nan() {
        let r = Range::new(0.0, 2.0).suspicious_above(1.0, "friction factors rarely exceed 1");
        assert_eq!(r.check("mu", &0.5, "1"), Ok(None));
        assert_eq!(r.check("mu", &0.0, "1"), Ok(None));
        assert!(
            r.check("mu", &2.0, "1").unwrap().is_some(),
            "the top end is legal"
        );
        assert_eq!(
            r.check("mu", &-1.0, "1"),
            Err("mu = -1: outside the valid range [0, 2]".into())
        );
        assert!(
            r.check("mu", &1.5, "1")
                .unwrap()
                .unwrap()
                .contains("suspicious")
        );
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(r.check("mu", &bad, "1").is_err(), "{bad}");
        }
        let s = Range::new(1e-6, 0.1);
        assert_eq!(
            s.check("max_time_step", &1e-300, "s"),
            Err("max_time_step = 1e-300 s: outside the valid range [1e-6, 0.1] s".into())
        );
        assert_eq!(Range::new(1, 4).describe("FrictionModel"), "[1, 4]");
        let k = Range::new(0.5, 1.0).suspicious_below(0.9, "worn bearings lose less");
        assert_eq!(k.check("k", &0.95, "1"), Ok(None));
        let w = k.check("k", &0.6, "1").unwrap().unwrap();
        assert!(
            w.starts_with("k = 0.6: legal but below 0.9, which is suspicious"),
            "{w}"
        );
    }

    #[test]
    fn huge_and_tiny_numbers_are_shown_in_scientific_notation() {
        use super::Bounded;
        assert_eq!(1e300.show(), "1e300");
        assert_eq!((-1.5e-300).show(), "-1.5e-300");
        assert_eq!(123456.0.show(), "123456");
        assert_eq!(f64::NEG_INFINITY.show(), "-inf");
        assert_eq!(
            Range::new(0.0, 1e7).check("x", &-1e300, "N"),
            Err("x = -1e300 N: outside the valid range [0, 1e7] N".into())
        );
    }
}
