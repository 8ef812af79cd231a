//! A shipped scene file's text for the chapter's own scene reader, which a figure then changes
//! as a value, as its controls say.
//!
//! A web page has no files to read, so the meshes a scene names by path are written into it as
//! triangles, from the same OBJ files compiled into the module.

use std::path::Path;

use anyhow::Context;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::shapes::TriangleMesh;
use toml::{Table, Value};

/// The scene file `text` with its meshes (by the paths it names them) taken from `meshes` and
/// written in as triangles.
///
/// # Errors
/// When the text is not TOML, or names a mesh that `meshes` lacks or cannot read.
pub fn inline_meshes(text: &str, meshes: &[(&str, &str)]) -> anyhow::Result<String> {
    let mut table: Table = text.parse().context("a shipped scene is not TOML")?;
    if let Some(Value::Array(shapes)) = table.get_mut("shapes") {
        let mut inlined = Vec::with_capacity(shapes.len());
        for shape in shapes.drain(..) {
            inlined.extend(inline_mesh(shape, meshes)?);
        }
        *shapes = inlined;
    }
    // A moving mesh (chapter 05) becomes its triangles, each with the mesh's motion.
    if let Some(Value::Array(moving)) = table.get_mut("moving") {
        let mut inlined = Vec::with_capacity(moving.len());
        for entry in moving.drain(..) {
            let Some(shape) = entry.get("shape") else {
                inlined.push(entry);
                continue;
            };
            for triangle in inline_mesh(shape.clone(), meshes)? {
                let mut entry = entry.clone();
                if let Some(table) = entry.as_table_mut() {
                    table.insert("shape".into(), triangle);
                }
                inlined.push(entry);
            }
        }
        *moving = inlined;
    }
    Ok(table.to_string())
}

/// A figure's render of its scene: `spp` samples per pixel at `size`, the scene's seed.
#[must_use]
pub fn overrides(spp: u32, size: glam::UVec2) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        resolution: Some(size),
        ..RenderOverrides::default()
    }
}

/// A number of a scene file: f32 values are written exactly.
fn number(x: f32) -> Value {
    Value::Float(f64::from(x))
}

/// A point `[x, y, z]`.
fn triple(p: glam::Vec3) -> Value {
    Value::Array(p.to_array().map(number).to_vec())
}

/// `shape`, or its triangles if it is a mesh (each with the mesh's other keys: its material,
/// its motion).
fn inline_mesh(shape: Value, meshes: &[(&str, &str)]) -> anyhow::Result<Vec<Value>> {
    let Some(table) = shape.as_table() else {
        return Ok(vec![shape]);
    };
    if table.get("type").and_then(Value::as_str) != Some("mesh") {
        return Ok(vec![shape]);
    }
    let path = table
        .get("path")
        .and_then(Value::as_str)
        .context("a mesh without a path")?;
    let (_, obj) = meshes
        .iter()
        .find(|(name, _)| *name == path)
        .with_context(|| format!("the mesh {path} is not compiled into the figures"))?;
    let mesh = TriangleMesh::parse_obj(obj, Path::new(path))?;
    let mut rest = table.clone();
    rest.remove("path");
    rest.insert("type".into(), "triangle".into());
    Ok(mesh
        .triangles
        .iter()
        .map(|corners| {
            let mut triangle = rest.clone();
            for (key, &corner) in ["p0", "p1", "p2"].into_iter().zip(corners) {
                triangle.insert(key.into(), triple(mesh.positions[corner as usize]));
            }
            Value::Table(triangle)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const OBJ: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";

    /// The tables of the array `name` of the scene's text.
    fn array(scene: &str, name: &str) -> Vec<Table> {
        let table: Table = scene.parse().expect("the text is TOML");
        let items = table[name].as_array().expect("an array").iter();
        items.filter_map(|v| v.as_table().cloned()).collect()
    }

    #[test]
    fn a_mesh_becomes_its_triangles_with_its_other_keys() {
        let text = "[[shapes]]\ntype = \"mesh\"\npath = \"m.obj\"\nmaterial = \"a\"\n\n\
                    [[shapes]]\ntype = \"sphere\"\ncentre = [0.0, 0.0, 0.0]\nradius = 1.0\n\
                    material = \"b\"\n";
        let scene = inline_meshes(text, &[("m.obj", OBJ)]).unwrap();
        let shapes = array(&scene, "shapes");
        assert_eq!(shapes.len(), 3);
        assert_eq!(shapes[0]["type"].as_str(), Some("triangle"));
        assert_eq!(shapes[1]["material"].as_str(), Some("a"));
        assert!(shapes[1].get("path").is_none());
        assert_eq!(shapes[1]["p1"], triple(glam::Vec3::new(1.0, 1.0, 0.0)));
        assert_eq!(shapes[2]["type"].as_str(), Some("sphere"));
    }

    #[test]
    fn a_moving_mesh_becomes_moving_triangles_with_its_motion() {
        let text = "[[moving]]\ntranslate = [0.0, 1.0, 0.0]\n[moving.shape]\ntype = \"mesh\"\n\
                    path = \"m.obj\"\nmaterial = \"a\"\n";
        let scene = inline_meshes(text, &[("m.obj", OBJ)]).unwrap();
        let moving = array(&scene, "moving");
        assert_eq!(moving.len(), 2);
        for entry in &moving {
            assert_eq!(entry["translate"], triple(glam::Vec3::Y));
            assert_eq!(entry["shape"]["type"].as_str(), Some("triangle"));
        }
    }

    #[test]
    fn a_mesh_that_is_not_compiled_in_is_an_error() {
        let text = "[[shapes]]\ntype = \"mesh\"\npath = \"other.obj\"\nmaterial = \"a\"\n";
        let error = inline_meshes(text, &[("m.obj", OBJ)]).unwrap_err();
        assert!(error.to_string().contains("other.obj"), "{error}");
    }
}
