//! The spectral renderer, built on the library's public API:
//!
//! - [`scene`]: the native scene description (serde; JSON), with Mitsuba
//!   3's defaults, and [`mitsuba`], the loader of Mitsuba 3 XML scenes
//!   that produces it (errors and warnings with line numbers);
//! - [`geometry`]: rays, triangles (watertight), meshes (and Wavefront OBJ),
//!   spheres, rectangles, disks, bounding boxes, area and cone sampling,
//!   robust ray offsets; [`bvh`]: a binned-SAH bounding-volume hierarchy;
//! - [`camera`]: Mitsuba's perspective and thin-lens sensors;
//! - [`film`]: XYZ (and optionally binned spectra) accumulated through
//!   Mitsuba's box and Gaussian reconstruction filters, in tiles merged in
//!   a fixed order;
//! - `material` (crate-private): Mitsuba 3's BSDFs (diffuse, conductor,
//!   roughconductor, dielectric, plastic, roughplastic, twosided),
//!   spectral, with Mitsuba's measured conductor indices;
//! - [`path`]: unidirectional path tracing with next-event estimation, MIS
//!   and Russian roulette, hero wavelengths, area, point, spot and constant
//!   emitters, spectral or (with [`path::Transport::Rgb`]) in linear sRGB;
//!   [`plan`]: how many wavelengths a scene needs and from which density;
//! - `spectra` (crate-private): scene spectra in the forms the integrator
//!   evaluates (sigmoid polynomials, 1 nm tables, RGB triples).

pub mod bvh;
pub mod camera;
pub(crate) mod conductors;
pub mod film;
pub mod geometry;
pub(crate) mod material;
pub mod mitsuba;
pub mod path;
pub mod plan;
pub mod scene;
pub(crate) mod spectra;
