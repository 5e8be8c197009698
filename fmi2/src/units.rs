//! SI units for `<UnitDefinitions>`, declared once for every FMU: name, base-unit exponents
//! and display units. A model lists the ones its variables use.

use crate::model_description::Unit;

/// Unit `N`.
pub const N: Unit = Unit {
    name: "N",
    base_unit: r#"kg="1" m="1" s="-2""#,
    display_units: &[("kN", "0.001")],
};

/// Unit `m`.
pub const M: Unit = Unit {
    name: "m",
    base_unit: r#"m="1""#,
    display_units: &[("ft", "3.280839895")],
};

/// Unit `m/s`.
pub const M_PER_S: Unit = Unit {
    name: "m/s",
    base_unit: r#"m="1" s="-1""#,
    display_units: &[("m/h", "3600")],
};

/// Unit `rad`.
pub const RAD: Unit = Unit {
    name: "rad",
    base_unit: r#"rad="1""#,
    display_units: &[("deg", "57.29577951308232")],
};

/// Unit `Pa`.
pub const PA: Unit = Unit {
    name: "Pa",
    base_unit: r#"kg="1" m="-1" s="-2""#,
    display_units: &[("bar", "1e-5")],
};

/// Unit `kg/m`.
pub const KG_PER_M: Unit = Unit {
    name: "kg/m",
    base_unit: r#"kg="1" m="-1""#,
    display_units: &[],
};

/// Unit `kg/m3`.
pub const KG_PER_M3: Unit = Unit {
    name: "kg/m3",
    base_unit: r#"kg="1" m="-3""#,
    display_units: &[],
};

/// Unit `Pa.s`.
pub const PA_S: Unit = Unit {
    name: "Pa.s",
    base_unit: r#"kg="1" m="-1" s="-1""#,
    display_units: &[],
};

/// Unit `m3/s`.
pub const M3_PER_S: Unit = Unit {
    name: "m3/s",
    base_unit: r#"m="3" s="-1""#,
    display_units: &[],
};

/// Unit `m2`.
pub const M2: Unit = Unit {
    name: "m2",
    base_unit: r#"m="2""#,
    display_units: &[],
};

/// Unit `N.s/m2`.
pub const N_S_PER_M2: Unit = Unit {
    name: "N.s/m2",
    base_unit: r#"kg="1" m="-1" s="-1""#,
    display_units: &[],
};

/// Unit `s`.
pub const S: Unit = Unit {
    name: "s",
    base_unit: r#"s="1""#,
    display_units: &[],
};

/// Unit `Hz`.
pub const HZ: Unit = Unit {
    name: "Hz",
    base_unit: r#"s="-1""#,
    display_units: &[],
};

/// Unit `1/s` (a rate).
pub const PER_S: Unit = Unit {
    name: "1/s",
    base_unit: r#"s="-1""#,
    display_units: &[],
};

/// Unit `rad/s`.
pub const RAD_PER_S: Unit = Unit {
    name: "rad/s",
    base_unit: r#"s="-1" rad="1""#,
    display_units: &[("rpm", "9.549296585513721")],
};

/// Unit `N.m`.
pub const N_M: Unit = Unit {
    name: "N.m",
    base_unit: r#"kg="1" m="2" s="-2""#,
    display_units: &[("kN.m", "0.001")],
};

/// Unit `kg.m2`.
pub const KG_M2: Unit = Unit {
    name: "kg.m2",
    base_unit: r#"kg="1" m="2""#,
    display_units: &[],
};

/// Unit `N.m.s/rad`.
pub const N_M_S_PER_RAD: Unit = Unit {
    name: "N.m.s/rad",
    base_unit: r#"kg="1" m="2" s="-1" rad="-1""#,
    display_units: &[],
};

/// Unit `N.m/rad`.
pub const N_M_PER_RAD: Unit = Unit {
    name: "N.m/rad",
    base_unit: r#"kg="1" m="2" s="-2" rad="-1""#,
    display_units: &[],
};

/// Unit `N.s/rad`.
pub const N_S_PER_RAD: Unit = Unit {
    name: "N.s/rad",
    base_unit: r#"kg="1" m="1" s="-1" rad="-1""#,
    display_units: &[],
};

/// Unit `W`.
pub const W: Unit = Unit {
    name: "W",
    base_unit: r#"kg="1" m="2" s="-3""#,
    display_units: &[("kW", "0.001")],
};

/// Unit `kg`.
pub const KG: Unit = Unit {
    name: "kg",
    base_unit: r#"kg="1""#,
    display_units: &[],
};

/// Unit `N/m`.
pub const N_PER_M: Unit = Unit {
    name: "N/m",
    base_unit: r#"kg="1" s="-2""#,
    display_units: &[],
};

/// Unit `N.s/m`.
pub const N_S_PER_M: Unit = Unit {
    name: "N.s/m",
    base_unit: r#"kg="1" s="-1""#,
    display_units: &[],
};

/// Unit `m/(s.N)`.
pub const M_PER_S_N: Unit = Unit {
    name: "m/(s.N)",
    base_unit: r#"kg="-1" s="1""#,
    display_units: &[],
};

/// Unit `m/(s2.N)`.
pub const M_PER_S2_N: Unit = Unit {
    name: "m/(s2.N)",
    base_unit: r#"kg="-1""#,
    display_units: &[],
};

/// Unit `1` (dimensionless).
pub const ONE: Unit = Unit {
    name: "1",
    base_unit: "",
    display_units: &[],
};
