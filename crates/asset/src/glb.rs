//! Binary glTF 2.0 (`.glb`) of a textured mesh: one mesh with positions, normals, MikkTSpace tangents, TEXCOORD_0
//! and u32 indices, one metallic–roughness material with `KHR_materials_specular` and a tangent-space normal map,
//! and its PNG textures embedded in the binary chunk. Tangents are written rather than left to viewers (glTF lets
//! them compute MikkTSpace when TANGENT is absent) because three.js then falls back to screen-space derivatives, a
//! different frame than the one the normal map was baked against.
//!
//! Layout (glTF 2.0 §4.4): a 12-byte header, the JSON chunk padded with spaces and the BIN chunk padded with zeros
//! to 4 bytes; every buffer view starts on a 4-byte boundary, which every accessor's component type needs.
//!
//! The specular lobe: glTF's dielectric reflectance at normal incidence is
//! F₀ = min(0.04 · specularColorFactor · specularColorTexture, 1) · specularFactor (ior 1.5). The texture holds
//! F₀ itself (sRGB-encoded, as the extension prescribes), so [`SPECULAR_COLOR_FACTOR`] = 1/0.04 = 25 and
//! specularFactor = 1 make the renderer's F₀ exactly the texture's.

use std::collections::BTreeMap;
use std::path::Path;

use gltf_json as json;
use json::validation::{Checked::Valid, USize64};

use crate::model::TexturedMesh;

/// `specularColorFactor` (every channel): 1/0.04, so the F₀ stored in the specular texture is the renderer's F₀.
pub const SPECULAR_COLOR_FACTOR: f32 = 25.0;
/// The extension that carries the specular colour.
pub const SPECULAR_EXTENSION: &str = "KHR_materials_specular";
/// GLB magic, "glTF".
const MAGIC: u32 = 0x4654_6C67;
/// GLB container version.
const VERSION: u32 = 2;
/// Chunk type of the JSON chunk, "JSON".
const CHUNK_JSON: u32 = 0x4E4F_534A;
/// Chunk type of the binary chunk, "BIN\0".
const CHUNK_BIN: u32 = 0x004E_4942;
/// WebGL's LINEAR_MIPMAP_LINEAR, LINEAR and CLAMP_TO_EDGE, as glTF samplers name them.
const SAMPLER: (json::texture::MinFilter, json::texture::MagFilter) = (
    json::texture::MinFilter::LinearMipmapLinear,
    json::texture::MagFilter::Linear,
);

/// The PNG textures of the material.
#[derive(Clone, Copy, Debug)]
pub struct GlbTextures<'a> {
    /// Base colour, sRGB.
    pub base_colour: &'a [u8],
    /// G = roughness, B = metalness, linear.
    pub metallic_roughness: &'a [u8],
    /// Specular F₀ colour, sRGB.
    pub specular: &'a [u8],
    /// Tangent-space normals, linear.
    pub normal: &'a [u8],
}

/// The bytes of a `.glb` of `mesh` (in the asset frame) with `textures`; `generator` goes into `asset.generator`.
pub fn glb_bytes(
    mesh: &TexturedMesh,
    textures: GlbTextures<'_>,
    generator: &str,
) -> Result<Vec<u8>, String> {
    mesh.check()?;
    let mut builder = Builder {
        root: json::Root {
            asset: json::Asset {
                generator: Some(generator.into()),
                ..json::Asset::default()
            },
            ..json::Root::default()
        },
        bin: Vec::new(),
    };
    let accessors = builder.mesh_accessors(mesh);
    let material = builder.material(textures);
    builder.scene(&accessors, material);
    builder.into_glb()
}

/// The glTF document and its binary chunk as they are built; every buffer view lies in the one buffer.
struct Builder {
    root: json::Root,
    bin: Vec<u8>,
}

/// The accessors of the mesh's vertex attributes and its indices.
struct MeshAccessors {
    positions: json::Index<json::Accessor>,
    normals: json::Index<json::Accessor>,
    uvs: json::Index<json::Accessor>,
    tangents: json::Index<json::Accessor>,
    indices: json::Index<json::Accessor>,
}

/// Little-endian bytes of `values`, as accessors read them.
fn float_bytes(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// Pads `bytes` with `fill` to a multiple of 4 bytes (glTF 2.0 §4.4's alignment).
fn pad_to_4(bytes: &mut Vec<u8>, fill: u8) {
    while !bytes.len().is_multiple_of(4) {
        bytes.push(fill);
    }
}

impl Builder {
    /// Appends `bytes` to the binary chunk on a 4-byte boundary and adds a buffer view of them.
    fn view(
        &mut self,
        bytes: &[u8],
        target: Option<json::buffer::Target>,
    ) -> json::Index<json::buffer::View> {
        pad_to_4(&mut self.bin, 0);
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    /// Adds an accessor of `count` elements of `view`; `bounds` are the min and max glTF requires of positions.
    fn accessor(
        &mut self,
        view: json::Index<json::buffer::View>,
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        bounds: Option<([f32; 3], [f32; 3])>,
    ) -> json::Index<json::Accessor> {
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min: bounds.map(|(lo, _)| json::Value::from(lo.to_vec())),
            max: bounds.map(|(_, hi)| json::Value::from(hi.to_vec())),
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    /// Writes the vertex attributes and indices of `mesh` into the binary chunk and describes them.
    fn mesh_accessors(&mut self, mesh: &TexturedMesh) -> MeshAccessors {
        use json::accessor::{ComponentType::F32, ComponentType::U32, Type};
        let target = Some(json::buffer::Target::ArrayBuffer);
        let positions = self.view(&float_bytes(mesh.positions.as_flattened()), target);
        let normals = self.view(&float_bytes(mesh.normals.as_flattened()), target);
        let uvs = self.view(&float_bytes(mesh.uvs.as_flattened()), target);
        let tangents = self.view(&float_bytes(mesh.tangents.as_flattened()), target);
        let index_bytes: Vec<u8> = mesh
            .triangles
            .iter()
            .flatten()
            .flat_map(|i| i.to_le_bytes())
            .collect();
        let indices = self.view(&index_bytes, Some(json::buffer::Target::ElementArrayBuffer));
        let vertices = mesh.positions.len();
        MeshAccessors {
            positions: self.accessor(positions, vertices, F32, Type::Vec3, Some(mesh.bounds())),
            normals: self.accessor(normals, vertices, F32, Type::Vec3, None),
            uvs: self.accessor(uvs, vertices, F32, Type::Vec2, None),
            tangents: self.accessor(tangents, vertices, F32, Type::Vec4, None),
            indices: self.accessor(indices, 3 * mesh.triangles.len(), U32, Type::Scalar, None),
        }
    }

    /// Embeds `png` in the binary chunk as an image and adds a texture of it read through `sampler`.
    fn texture(
        &mut self,
        png: &[u8],
        name: &str,
        sampler: json::Index<json::texture::Sampler>,
    ) -> json::texture::Info {
        let image_view = self.view(png, None);
        let image = self.root.push(json::Image {
            buffer_view: Some(image_view),
            mime_type: Some(json::image::MimeType("image/png".into())),
            name: Some(name.into()),
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        let texture = self.root.push(json::Texture {
            name: Some(name.into()),
            sampler: Some(sampler),
            source: image,
            extensions: None,
            extras: Default::default(),
        });
        json::texture::Info {
            index: texture,
            tex_coord: 0,
            extensions: None,
            extras: Default::default(),
        }
    }

    /// The metallic–roughness material with its normal map and `KHR_materials_specular`, textures embedded.
    fn material(&mut self, textures: GlbTextures<'_>) -> json::Index<json::Material> {
        let sampler = self.root.push(json::texture::Sampler {
            min_filter: Some(Valid(SAMPLER.0)),
            mag_filter: Some(Valid(SAMPLER.1)),
            wrap_s: Valid(json::texture::WrappingMode::ClampToEdge),
            wrap_t: Valid(json::texture::WrappingMode::ClampToEdge),
            ..json::texture::Sampler::default()
        });
        let base_colour = self.texture(textures.base_colour, "base_colour", sampler);
        let metallic_roughness =
            self.texture(textures.metallic_roughness, "metallic_roughness", sampler);
        let specular = self.texture(textures.specular, "specular", sampler);
        let normal = self.texture(textures.normal, "normal", sampler);
        let material = self.root.push(json::Material {
            name: Some("surface".into()),
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_texture: Some(base_colour),
                metallic_roughness_texture: Some(metallic_roughness),
                // Both factors multiply the texture's values, which are the materials themselves.
                metallic_factor: json::material::StrengthFactor(1.0),
                roughness_factor: json::material::StrengthFactor(1.0),
                ..json::material::PbrMetallicRoughness::default()
            },
            normal_texture: Some(json::material::NormalTexture {
                index: normal.index,
                scale: 1.0,
                tex_coord: 0,
                extensions: None,
                extras: Default::default(),
            }),
            extensions: Some(json::extensions::material::Material {
                specular: Some(json::extensions::material::Specular {
                    specular_factor: json::extensions::material::SpecularFactor(1.0),
                    specular_texture: None,
                    specular_color_factor: json::extensions::material::SpecularColorFactor(
                        [SPECULAR_COLOR_FACTOR; 3],
                    ),
                    specular_color_texture: Some(specular),
                    extras: Default::default(),
                }),
                ..json::extensions::material::Material::default()
            }),
            ..json::Material::default()
        });
        self.root.extensions_used.push(SPECULAR_EXTENSION.into());
        material
    }

    /// The one mesh of `accessors` and `material`, its node and the default scene holding it.
    fn scene(&mut self, accessors: &MeshAccessors, material: json::Index<json::Material>) {
        let primitive = json::mesh::Primitive {
            attributes: BTreeMap::from([
                (Valid(json::mesh::Semantic::Positions), accessors.positions),
                (Valid(json::mesh::Semantic::Normals), accessors.normals),
                (Valid(json::mesh::Semantic::TexCoords(0)), accessors.uvs),
                (Valid(json::mesh::Semantic::Tangents), accessors.tangents),
            ]),
            extensions: None,
            extras: Default::default(),
            indices: Some(accessors.indices),
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        };
        let mesh = self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some("surface".into()),
            primitives: vec![primitive],
            weights: None,
        });
        let node = self.root.push(json::Node {
            mesh: Some(mesh),
            name: Some("surface".into()),
            ..json::Node::default()
        });
        let scene = self.root.push(json::Scene {
            extensions: None,
            extras: Default::default(),
            name: None,
            nodes: vec![node],
        });
        self.root.scene = Some(scene);
    }

    /// The container: the header, the JSON chunk padded with spaces and the BIN chunk padded with zeros.
    fn into_glb(self) -> Result<Vec<u8>, String> {
        let Self { mut root, mut bin } = self;
        pad_to_4(&mut bin, 0);
        root.push(json::Buffer {
            byte_length: USize64::from(bin.len()),
            name: None,
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        let mut text = root.to_vec().map_err(|e| e.to_string())?;
        pad_to_4(&mut text, b' ');
        let total = 12 + 8 + text.len() + 8 + bin.len();
        let total = u32::try_from(total).map_err(|_| {
            format!("the model needs {total} bytes, over the 4 GiB a .glb can hold")
        })?;
        let mut out = Vec::with_capacity(total as usize);
        for word in [MAGIC, VERSION, total, text.len() as u32, CHUNK_JSON] {
            out.extend_from_slice(&word.to_le_bytes());
        }
        out.extend_from_slice(&text);
        for word in [bin.len() as u32, CHUNK_BIN] {
            out.extend_from_slice(&word.to_le_bytes());
        }
        out.extend_from_slice(&bin);
        Ok(out)
    }
}

/// Writes [`glb_bytes`] to `path` through a temporary file.
pub fn write_glb(
    path: &Path,
    mesh: &TexturedMesh,
    textures: GlbTextures<'_>,
    generator: &str,
) -> Result<(), scene::error::SceneError> {
    let bytes =
        glb_bytes(mesh, textures, generator).map_err(|e| scene::error::SceneError::new(path, e))?;
    scene::error::write_atomically(path, |tmp| {
        std::fs::write(tmp, &bytes).map_err(|e| e.to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::textures::{Encoding, grey_png, rgb_png};

    fn quad() -> TexturedMesh {
        TexturedMesh {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 0.0, -1.0],
                [0.0, 0.0, -1.0],
            ],
            normals: vec![[0.0, 1.0, 0.0]; 4],
            tangents: vec![[1.0, 0.0, 0.0, 1.0]; 4],
            uvs: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        }
    }

    #[test]
    fn the_glb_parses_back_with_its_counts_material_and_embedded_textures() {
        let mesh = quad();
        let colour = rgb_png(&[[0.5, 0.2, 0.1]; 16], 4, Encoding::Srgb).unwrap();
        let mr = rgb_png(&[[0.0, 0.7, 0.0]; 16], 4, Encoding::Linear).unwrap();
        let spec = grey_png([0.04; 16].into_iter(), 4).unwrap();
        let normal = rgb_png(&[[0.5, 0.5, 1.0]; 16], 4, Encoding::Linear).unwrap();
        let textures = GlbTextures {
            base_colour: &colour,
            metallic_roughness: &mr,
            specular: &spec,
            normal: &normal,
        };
        let bytes = glb_bytes(&mesh, textures, "test").unwrap();
        assert_eq!(bytes.len() % 4, 0);
        assert_eq!(&bytes[..4], b"glTF");
        let glb = gltf::Gltf::from_slice(&bytes).unwrap();
        let doc = &glb.document;
        assert_eq!(doc.meshes().count(), 1);
        assert_eq!(doc.materials().count(), 1);
        assert_eq!(doc.textures().count(), 4);
        assert_eq!(
            doc.extensions_used().collect::<Vec<_>>(),
            [SPECULAR_EXTENSION]
        );
        let primitive = doc.meshes().next().unwrap().primitives().next().unwrap();
        let positions = primitive.get(&gltf::Semantic::Positions).unwrap();
        assert_eq!(positions.count(), 4);
        assert_eq!(
            positions.min().unwrap(),
            serde_json::json!([0.0, 0.0, -1.0])
        );
        assert_eq!(primitive.get(&gltf::Semantic::Normals).unwrap().count(), 4);
        let tangents = primitive.get(&gltf::Semantic::Tangents).unwrap();
        assert_eq!(
            (tangents.count(), tangents.dimensions()),
            (4, gltf::accessor::Dimensions::Vec4)
        );
        assert_eq!(
            primitive
                .get(&gltf::Semantic::TexCoords(0))
                .unwrap()
                .count(),
            4
        );
        assert_eq!(primitive.indices().unwrap().count(), 6);
        let material = primitive.material();
        let pbr = material.pbr_metallic_roughness();
        assert!(pbr.base_color_texture().is_some() && pbr.metallic_roughness_texture().is_some());
        let specular = material.specular().unwrap();
        assert_eq!(specular.specular_color_factor(), [SPECULAR_COLOR_FACTOR; 3]);
        assert!(specular.specular_color_texture().is_some());
        // The embedded images are the PNGs given, read through their buffer views.
        let blob = glb.blob.as_ref().unwrap();
        let view_bytes = |texture: gltf::Texture<'_>| match texture.source().source() {
            gltf::image::Source::View { view, mime_type } => {
                assert_eq!(mime_type, "image/png");
                assert_eq!(view.offset() % 4, 0);
                blob[view.offset()..view.offset() + view.length()].to_vec()
            }
            gltf::image::Source::Uri { .. } => panic!("textures are embedded"),
        };
        assert_eq!(
            view_bytes(pbr.base_color_texture().unwrap().texture()),
            colour
        );
        assert_eq!(
            view_bytes(specular.specular_color_texture().unwrap().texture()),
            spec
        );
        let normal_texture = material.normal_texture().unwrap();
        assert_eq!(normal_texture.scale(), 1.0);
        assert_eq!(view_bytes(normal_texture.texture()), normal);
        let index_view = primitive.indices().unwrap().view().unwrap();
        let first = &blob[index_view.offset()..index_view.offset() + 12];
        assert_eq!(first, [0u32, 1, 2].map(u32::to_le_bytes).concat());
    }

    #[test]
    fn an_inconsistent_mesh_is_refused() {
        let mut mesh = quad();
        mesh.normals.pop();
        let textures = GlbTextures {
            base_colour: &[],
            metallic_roughness: &[],
            specular: &[],
            normal: &[],
        };
        let err = glb_bytes(&mesh, textures, "test").unwrap_err();
        assert!(err.contains("normals"), "{err}");
    }
}
