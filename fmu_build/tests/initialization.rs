//! No algebraic loop at initialization in the SSP systems `fmu_build` packages
//! (`Rig.ssp`, `Drilling.ssp`), read structurally from the generated model descriptions:
//! an initial unknown depends on the knowns its `<InitialUnknowns>` entry lists, or on
//! every input when it lists none (FMI 2.0 §2.2.8); a connection makes an output a known
//! of the input it feeds. OMSimulator, which reported a 3-variable loop on Rig.ssp when the
//! drawworks declared no dependencies, is not installable here (its PyPI package downloads
//! its binaries from elsewhere), so this test reads the graph it would.

use std::collections::HashMap;
use std::path::Path;

/// One FMU's initialization graph: its inputs, and each output's knowns (`None`: every input).
struct Structure {
    inputs: Vec<String>,
    initial: HashMap<String, Option<Vec<String>>>,
}

/// The value of attribute `name` in the XML element `line`, if it has one.
fn attribute<'a>(line: &'a str, name: &str) -> Option<&'a str> {
    let start = line.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(&line[start..start + line[start..].find('"')?])
}

/// The initialization graph of a generated model description.
fn structure(xml: &str) -> Structure {
    let mut names = Vec::new();
    let mut inputs = Vec::new();
    let mut initial = HashMap::new();
    let mut in_initial = false;
    for line in xml.lines() {
        if line.contains("<ScalarVariable ") {
            let name = attribute(line, "name").expect("a name").to_string();
            if attribute(line, "causality") == Some("input") {
                inputs.push(name.clone());
            }
            names.push(name);
        }
        in_initial |= line.contains("<InitialUnknowns>");
        if line.contains("</InitialUnknowns>") {
            in_initial = false;
        }
        if in_initial && line.contains("<Unknown ") {
            let index: usize = attribute(line, "index").unwrap().parse().unwrap();
            let knowns = attribute(line, "dependencies").map(|d| {
                d.split_whitespace()
                    .map(|i| names[i.parse::<usize>().unwrap() - 1].clone())
                    .collect()
            });
            initial.insert(names[index - 1].clone(), knowns);
        }
    }
    Structure { inputs, initial }
}

/// A connection of an SSP system: (from component, output, to component, input).
type Link = (String, String, String, String);

/// The connections of a `SystemStructure.ssd`.
fn connections(ssd: &str) -> Vec<Link> {
    ssd.lines()
        .filter(|l| l.contains("<ssd:Connection "))
        .map(|l| {
            let a = |n| attribute(l, n).expect("a connection attribute").to_string();
            (
                a("startElement"),
                a("startConnector"),
                a("endElement"),
                a("endConnector"),
            )
        })
        .collect()
}

/// The initialization graph of `system` (component -> structure) with its `links`: known ->
/// unknown within an FMU, output -> input along a connection.
fn graph(system: &HashMap<&str, Structure>, links: &[Link]) -> HashMap<String, Vec<String>> {
    let mut edges: HashMap<String, Vec<String>> = HashMap::new();
    for (component, s) in system {
        for (output, knowns) in &s.initial {
            for known in knowns.as_ref().unwrap_or(&s.inputs) {
                edges
                    .entry(format!("{component}.{known}"))
                    .or_default()
                    .push(format!("{component}.{output}"));
            }
        }
    }
    for (a, output, b, input) in links {
        edges
            .entry(format!("{a}.{output}"))
            .or_default()
            .push(format!("{b}.{input}"));
    }
    edges
}

/// Whether `to` can be reached from `from` along the `edges`.
fn reaches(edges: &HashMap<String, Vec<String>>, from: &str, to: &str) -> bool {
    let (mut seen, mut next) = (vec![from.to_string()], vec![from.to_string()]);
    while let Some(node) = next.pop() {
        for n in edges.get(&node).into_iter().flatten() {
            if n == to {
                return true;
            }
            if !seen.contains(n) {
                seen.push(n.clone());
                next.push(n.clone());
            }
        }
    }
    false
}

/// A cycle of the initialization graph of `system` (component -> structure), as the
/// variables along it, or `None`.
fn initialization_loop(system: &HashMap<&str, Structure>, links: &[Link]) -> Option<Vec<String>> {
    let edges = graph(system, links);
    // Depth-first search for a back edge.
    fn visit(
        node: &str,
        edges: &HashMap<String, Vec<String>>,
        path: &mut Vec<String>,
        done: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|n| n == node) {
            return Some(path[at..].to_vec());
        }
        if done.iter().any(|n| n == node) {
            return None;
        }
        path.push(node.to_string());
        for next in edges.get(node).into_iter().flatten() {
            if let Some(cycle) = visit(next, edges, path, done) {
                return Some(cycle);
            }
        }
        path.pop();
        done.push(node.to_string());
        None
    }
    let (mut path, mut done) = (Vec::new(), Vec::new());
    let mut starts: Vec<&String> = edges.keys().collect();
    starts.sort();
    starts
        .into_iter()
        .find_map(|n| visit(n, &edges, &mut path, &mut done))
}

/// Each SSP system's components, by the FMU their `source` names.
fn systems() -> Vec<(String, HashMap<&'static str, Structure>, Vec<Link>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let string = dynamic_torque_drag_fmu::model_description::DESCRIPTION.model_description_xml();
    let drawworks = drawworks_fmu::model_description::DESCRIPTION.model_description_xml();
    ["rig", "rig/drilling"]
        .into_iter()
        .map(|folder| {
            let ssd = std::fs::read_to_string(root.join(folder).join("SystemStructure.ssd"))
                .expect("the system structure");
            assert!(ssd.contains("name=\"string\"") && ssd.contains("DynamicTorqueDrag.fmu"));
            assert!(ssd.contains("name=\"drawworks\"") && ssd.contains("Drawworks.fmu"));
            let system = HashMap::from([
                ("string", structure(&string)),
                ("drawworks", structure(&drawworks)),
            ]);
            (folder.to_string(), system, connections(&ssd))
        })
        .collect()
}

#[test]
fn no_ssp_system_has_an_initialization_loop() {
    for (folder, system, links) in systems() {
        // The hook's three connections; the rig's trips add the slips' load.
        let slips = folder == "rig";
        assert_eq!(links.len(), 3 + usize::from(slips), "{folder}: {links:?}");
        let slips_link = links.iter().any(|(a, out, b, inp)| {
            (a.as_str(), out.as_str(), b.as_str(), inp.as_str())
                == ("string", "slips_load", "drawworks", "slips_load")
        });
        assert_eq!(
            slips_link, slips,
            "{folder}: string.slips_load -> drawworks.slips_load"
        );
        assert_eq!(initialization_loop(&system, &links), None, "{folder}");
    }
}

#[test]
fn undeclared_drawworks_dependencies_would_close_the_reported_loop() {
    // What OMSimulator saw before the drawworks declared its initial dependencies: every
    // output on every known, hook_load included.
    for (folder, mut system, links) in systems() {
        let drawworks = system.get_mut("drawworks").unwrap();
        for knowns in drawworks.initial.values_mut() {
            *knowns = None;
        }
        assert!(initialization_loop(&system, &links).is_some(), "{folder}");
        // The reported loop runs through the hook load (Rig.ssp has a second one through
        // the slips' load, which the depth-first search may find first).
        let edges = graph(&system, &links);
        assert!(
            reaches(&edges, "drawworks.hook_load", "string.hook_load"),
            "{folder}: no loop through the hook load"
        );
    }
}
