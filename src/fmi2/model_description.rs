//! `modelDescription.xml`, generated from the variable tables of [`super::variables`].

use std::fmt::Write;

use super::variables::{
    BOOLEANS, Causality, FRICTION_MODEL_ITEMS, INITIAL_FRICTION_ITEMS, INTEGERS, REALS, STRINGS,
    Values, Variable,
};

/// Model name and identifier (the shared library is `<MODEL_IDENTIFIER>.so`).
pub const MODEL_IDENTIFIER: &str = "DynamicTorqueDrag";
/// GUID of this model description; checked at instantiation. Change it whenever the
/// variables change.
pub const GUID: &str = "{5b0e6a8e-3f1d-4c2a-9d7e-2a1f0c9b7d41}";

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn display_unit(unit: &str) -> &'static str {
    match unit {
        "N" => " declaredType=\"Force\"",
        "rad" => " declaredType=\"Angle\"",
        "Pa" => " declaredType=\"Pressure\"",
        _ => "",
    }
}

/// Where the ModelVariables list stands: the 1-based index of the next variable, and the
/// indices of the outputs so far (for ModelStructure).
#[derive(Default)]
struct Listing {
    xml: String,
    count: usize,
    outputs: Vec<usize>,
}

/// Opens a ScalarVariable element; `continuous` is false for non-Real types.
fn head<T>(listing: &mut Listing, v: &Variable<T>, continuous: bool) {
    listing.count += 1;
    let time = if continuous { "continuous" } else { "discrete" };
    let (variability, initial) = match v.causality {
        Causality::Parameter => ("fixed", " initial=\"exact\""),
        Causality::Input => (time, ""),
        Causality::Output => {
            listing.outputs.push(listing.count);
            (time, " initial=\"calculated\"")
        }
    };
    let xml = &mut listing.xml;
    writeln!(
        xml,
        "    <ScalarVariable name=\"{}\" valueReference=\"{}\" causality=\"{}\" variability=\"{}\"{} description=\"{}\">",
        v.name,
        v.vr,
        v.causality.as_str(),
        variability,
        initial,
        escape(v.description)
    )
    .expect("writing to a String");
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    let defaults = Values::default();
    let mut xml = String::new();
    xml += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    write!(
        xml,
        concat!(
            "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{id}\" guid=\"{guid}\"\n",
            "  description=\"Dynamic torque and drag of a drill string: hook displacement and WOB in, hook load out\"\n",
            "  generationTool=\"dynamic_torque_drag {version}\" version=\"{version}\"\n",
            "  variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n",
            "  <CoSimulation modelIdentifier=\"{id}\" needsExecutionTool=\"false\"\n",
            "    canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"true\"\n",
            "    maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\"\n",
            "    canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"\n",
            "    providesDirectionalDerivative=\"false\"/>\n",
        ),
        id = MODEL_IDENTIFIER,
        guid = GUID,
        version = env!("CARGO_PKG_VERSION"),
    )
    .expect("writing to a String");
    xml += concat!(
        "  <UnitDefinitions>\n",
        "    <Unit name=\"N\"><BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/><DisplayUnit name=\"kN\" factor=\"0.001\"/></Unit>\n",
        "    <Unit name=\"m\"><BaseUnit m=\"1\"/><DisplayUnit name=\"ft\" factor=\"3.280839895\"/></Unit>\n",
        "    <Unit name=\"m/s\"><BaseUnit m=\"1\" s=\"-1\"/></Unit>\n",
        "    <Unit name=\"rad\"><BaseUnit rad=\"1\"/><DisplayUnit name=\"deg\" factor=\"57.29577951308232\"/></Unit>\n",
        "    <Unit name=\"Pa\"><BaseUnit kg=\"1\" m=\"-1\" s=\"-2\"/><DisplayUnit name=\"bar\" factor=\"1e-5\"/></Unit>\n",
        "    <Unit name=\"kg/m\"><BaseUnit kg=\"1\" m=\"-1\"/></Unit>\n",
        "    <Unit name=\"kg/m3\"><BaseUnit kg=\"1\" m=\"-3\"/></Unit>\n",
        "    <Unit name=\"Pa.s\"><BaseUnit kg=\"1\" m=\"-1\" s=\"-1\"/></Unit>\n",
        "    <Unit name=\"m3/s\"><BaseUnit m=\"3\" s=\"-1\"/></Unit>\n",
        "    <Unit name=\"N.s/m2\"><BaseUnit kg=\"1\" m=\"-1\" s=\"-1\"/></Unit>\n",
        "    <Unit name=\"s\"><BaseUnit s=\"1\"/></Unit>\n",
        "    <Unit name=\"1\"/>\n",
        "  </UnitDefinitions>\n",
        "  <TypeDefinitions>\n",
        "    <SimpleType name=\"Force\"><Real quantity=\"Force\" unit=\"N\" displayUnit=\"kN\"/></SimpleType>\n",
        "    <SimpleType name=\"Angle\"><Real quantity=\"Angle\" unit=\"rad\" displayUnit=\"deg\"/></SimpleType>\n",
        "    <SimpleType name=\"Pressure\"><Real quantity=\"Pressure\" unit=\"Pa\" displayUnit=\"bar\"/></SimpleType>\n",
    );
    for (name, items) in [
        ("FrictionModel", FRICTION_MODEL_ITEMS),
        ("InitialFriction", INITIAL_FRICTION_ITEMS),
    ] {
        writeln!(xml, "    <SimpleType name=\"{name}\"><Enumeration>").expect("String");
        for (i, (item, description)) in items.iter().enumerate() {
            writeln!(
                xml,
                "      <Item name=\"{item}\" value=\"{}\" description=\"{}\"/>",
                i + 1,
                escape(description)
            )
            .expect("String");
        }
        xml += "    </Enumeration></SimpleType>\n";
    }
    xml += "  </TypeDefinitions>\n";
    xml += "  <DefaultExperiment startTime=\"0\" stopTime=\"60\" stepSize=\"0.01\"/>\n";
    xml += "  <ModelVariables>\n";
    let mut l = Listing {
        xml,
        ..Default::default()
    };
    for v in REALS {
        head(&mut l, v, true);
        let start = if v.causality == Causality::Output {
            String::new()
        } else {
            format!(" start=\"{:?}\"", (v.get)(&defaults))
        };
        let (declared, unit) = (display_unit(v.unit), v.unit);
        writeln!(l.xml, "      <Real{declared} unit=\"{unit}\"{start}/>").expect("String");
        l.xml += "    </ScalarVariable>\n";
    }
    for v in INTEGERS {
        head(&mut l, v, false);
        let (declared, start) = (v.unit, (v.get)(&defaults));
        writeln!(
            l.xml,
            "      <Enumeration declaredType=\"{declared}\" start=\"{start}\"/>"
        )
        .expect("String");
        l.xml += "    </ScalarVariable>\n";
    }
    for v in BOOLEANS {
        head(&mut l, v, false);
        writeln!(l.xml, "      <Boolean start=\"{}\"/>", (v.get)(&defaults)).expect("String");
        l.xml += "    </ScalarVariable>\n";
    }
    for v in STRINGS {
        head(&mut l, v, false);
        if v.causality == Causality::Output {
            l.xml += "      <String/>\n";
        } else {
            writeln!(
                l.xml,
                "      <String start=\"{}\"/>",
                escape(&(v.get)(&defaults))
            )
            .expect("String");
        }
        l.xml += "    </ScalarVariable>\n";
    }
    let Listing {
        mut xml, outputs, ..
    } = l;
    xml += "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
    for i in &outputs {
        writeln!(xml, "      <Unknown index=\"{i}\" dependencies=\"\"/>").expect("String");
    }
    xml += "    </Outputs>\n    <InitialUnknowns>\n";
    for i in &outputs {
        writeln!(xml, "      <Unknown index=\"{i}\"/>").expect("String");
    }
    xml += "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
    xml
}

/// `documentation/index.html`: what the FMU models, every variable with its unit, an example.
pub fn documentation_html() -> String {
    let defaults = Values::default();
    let mut rows = String::new();
    let mut row =
        |name: &str, causality: Causality, unit: &str, start: String, description: &str| {
            writeln!(
                rows,
                "<tr><td><code>{name}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                causality.as_str(),
                escape(unit),
                escape(&start),
                escape(description)
            )
            .expect("String");
        };
    for v in REALS {
        let start = if v.causality == Causality::Output {
            String::new()
        } else {
            format!("{}", (v.get)(&defaults))
        };
        row(v.name, v.causality, v.unit, start, v.description);
    }
    for (v, items) in INTEGERS
        .iter()
        .zip([FRICTION_MODEL_ITEMS, INITIAL_FRICTION_ITEMS])
    {
        let names: Vec<String> = items
            .iter()
            .enumerate()
            .map(|(i, (n, _))| format!("{} = {n}", i + 1))
            .collect();
        let start = items[(v.get)(&defaults) as usize - 1].0.to_string();
        row(
            v.name,
            v.causality,
            &format!("enumeration: {}", names.join(", ")),
            start,
            v.description,
        );
    }
    for v in BOOLEANS {
        row(
            v.name,
            v.causality,
            "boolean",
            (v.get)(&defaults).to_string(),
            v.description,
        );
    }
    for v in STRINGS {
        row(
            v.name,
            v.causality,
            "string",
            (v.get)(&defaults),
            v.description,
        );
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}td,th{{border:1px solid #ccc;padding:.2em .5em}}table{{border-collapse:collapse}}</style>
</head><body>
<h1>{id} {version}</h1>
<p>A dynamic torque-and-drag model of a drill string (FMI 2.0 Co-Simulation). The string is a soft
string in continuous contact with the wellbore; its axial motion follows the wave equation
ρA u<sub>tt</sub> = (EA u<sub>s</sub>)<sub>s</sub> + f + μN, solved by explicit central differences
with Karnopp stick/slip friction, buoyancy and Bingham-plastic mud flow. The hook displacement
(positive down, 0 at the start) and the weight on bit are inputs; the hook load is the main output.
The comparison models (static soft string, rigid string, elastic with constant friction direction)
are selectable with <code>friction_model</code>.</p>
<p>The FMU sub-steps each communication step internally (at most <code>max_time_step</code>, and at most 0.9 of
the CFL limit). When the master sets input derivatives (<code>canInterpolateInputs</code>, orders 1 and 2)
the inputs follow them over the step. Without them the WOB is held and the hook moves linearly
from where it is to the value just set, reaching it at the end of the step: a hook that jumped
would shake the string and falsify the friction. The state can be stored, restored and serialized.</p>
<p>The default parameters are the paper's case: vertical to 1000 m, build at R = 300 m to 90°,
horizontal to 2700 m MD; 5-inch drill pipe of 29.05 kg/m; mud 1.1 g/cm³, PV 20 mPa·s, YP 3 Pa; μ<sub>d</sub> = 0.2,
μ<sub>s</sub> = 0.25. <code>resources/</code> holds an example survey (<code>example_survey.csv</code>) and string table
(<code>example_string.csv</code>); relative file names resolve there.</p>
<h2>Example (fmpy)</h2>
<pre>import numpy as np, fmpy
t = np.arange(0, 60.01, 0.01)
u = np.interp(t, [0, 5, 25, 60], [0, 0, -10, -10])   # trip out 10 m
signals = np.array(list(zip(t, u, 0 * t)), dtype=[("time", float), ("hook_displacement", float), ("wob", float)])
result = fmpy.simulate_fmu("{id}.fmu", stop_time=60, output_interval=0.01, input=signals,
                           output=["hook_load"])</pre>
<h2>Variables</h2>
<table><tr><th>name</th><th>causality</th><th>unit</th><th>default</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        id = MODEL_IDENTIFIER,
        version = env!("CARGO_PKG_VERSION"),
    )
}
