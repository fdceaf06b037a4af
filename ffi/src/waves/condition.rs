//! The condition of a ship in waves through the C ABI: rigid body, contacts, sections and
//! seabed, afloat or from a grounded equilibrium (hydrodynamics.md §4).

use super::*;

/// The ship's rigid body: mass, centre of gravity (x in the hull's datum, KG above the
/// baseline) and radii of gyration about G.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpRigidBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// LCG, m.
    pub cog_x_m: f64,
    /// KG, m.
    pub cog_z_m: f64,
    /// Roll radius of gyration, m.
    pub gyradius_roll_m: f64,
    /// Pitch radius of gyration, m.
    pub gyradius_pitch_m: f64,
    /// Yaw radius of gyration, m.
    pub gyradius_yaw_m: f64,
}

/// One contact with the ground: soil, patch (centre of its base in hull coordinates: x in
/// the hull's datum, y to port, z above the baseline) and the static reaction it carries.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpContact {
    /// The soil.
    pub soil: SsmlpSoil,
    /// Contact length along the ship, m.
    pub length_m: f64,
    /// Contact breadth, m.
    pub breadth_m: f64,
    /// Embedment, m.
    pub embedment_m: f64,
    /// Base centre x (hull datum), m.
    pub x_m: f64,
    /// Base centre y (to port), m.
    pub y_m: f64,
    /// Base centre height above the baseline, m.
    pub z_m: f64,
    /// Static ground reaction on this contact, N (≥ 0).
    pub static_reaction_n: f64,
    /// Centre of the static reaction along the ship (hull datum), m: within the contact's
    /// length (`x_m` ± `length_m`/2); the reaction is spread over the contact by the shelf
    /// rule about this centre.
    pub static_reaction_x_m: f64,
}

/// One loading condition in waves (with the hull passed alongside).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SsmlpCondition {
    /// The water.
    pub env: SsmlpEnvironment,
    /// Draft at the aft perpendicular, m.
    pub draft_aft_m: f64,
    /// Draft at the forward perpendicular, m.
    pub draft_fwd_m: f64,
    /// Mass and inertia.
    pub body: SsmlpRigidBody,
    /// Contacts used (0: free floating).
    pub n_contacts: u32,
    /// Multipoles per section (0: the default; Lewis sections).
    pub n_multipoles: u32,
    /// How the sections are solved: `SSMLP_SECTIONS_CLOSE_FIT` (the builders' choice) or
    /// `SSMLP_SECTIONS_LEWIS` (deep water only).
    pub sections: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// The contacts.
    pub contacts: [SsmlpContact; SSMLP_MAX_CONTACTS],
    /// x of the reference point R (hull datum), m; R is on the waterline there...
    pub reference_x_m: f64,
    /// ... raised by this much, m (0: the paper's choice).
    pub reference_height_m: f64,
    /// Viscous roll damping, fraction of critical (0: off).
    pub roll_damping_fraction: f64,
    /// The smallest keel gap a close-fit section is solved with, m (0: 5 % of the station's
    /// draft); a station with less water under its keel uses it and is flagged
    /// (`SSMLP_SECTION_FLAG_MIN_GAP`).
    pub min_gap_m: f64,
    /// Aft end of a shelf the keel rests on (hull datum), m: over the shelf the depth is the
    /// keel's (so the smallest gap applies). Set both ends for a shelf or penetrable shelf
    /// grounding (the scenario's contact ends); equal ends (the builders' 0, 0): no shelf.
    pub shelf_aft_x_m: f64,
    /// Forward end of the shelf, m.
    pub shelf_fwd_x_m: f64,
    /// Damping from outside the model about R, SI, row-major `[j][k]`: the load in mode j
    /// per unit velocity in mode k (a measured viscous damping; the builders' zeros: none).
    /// It acts at R, and the sectional loads take it there.
    pub extra_damping: [[f64; 6]; 6],
    /// Stiffness from outside the model about R, SI, row-major (a towline, moorings, beach
    /// gear; zeros: none).
    pub extra_stiffness: [[f64; 6]; 6],
}

/// Sections by the close-fit hybrid method on the stations' own offsets, in each station's
/// depth (docs/finite-depth.md).
pub const SSMLP_SECTIONS_CLOSE_FIT: u32 = 0;
/// Sections by the paper's Lewis forms and multipoles: deep water only.
pub const SSMLP_SECTIONS_LEWIS: u32 = 1;
const _: () = assert!(SSMLP_SECTIONS_CLOSE_FIT == SectionMethod::CloseFit as u32);
const _: () = assert!(SSMLP_SECTIONS_LEWIS == SectionMethod::Lewis as u32);

/// The section method of a C code.
fn section_method(code: u32) -> ssmlp_core::Result<SectionMethod> {
    match code {
        SSMLP_SECTIONS_CLOSE_FIT => Ok(SectionMethod::CloseFit),
        SSMLP_SECTIONS_LEWIS => Ok(SectionMethod::Lewis),
        _ => Err(Error::invalid(Field::SectionMethod, code as f64)),
    }
}

impl From<&SsmlpContact> for Contact {
    fn from(c: &SsmlpContact) -> Contact {
        Contact {
            soil: Soil::from(c.soil),
            patch: ContactPatch {
                length_m: c.length_m,
                breadth_m: c.breadth_m,
                embedment_m: c.embedment_m,
                position: Vec3 {
                    x: c.x_m,
                    y: c.y_m,
                    z: c.z_m,
                },
            },
            static_reaction_n: c.static_reaction_n,
            static_reaction_x_m: c.static_reaction_x_m,
        }
    }
}

impl From<&Contact> for SsmlpContact {
    fn from(c: &Contact) -> SsmlpContact {
        let p = c.patch;
        SsmlpContact {
            soil: c.soil.into(),
            length_m: p.length_m,
            breadth_m: p.breadth_m,
            embedment_m: p.embedment_m,
            x_m: p.position.x,
            y_m: p.position.y,
            z_m: p.position.z,
            static_reaction_n: c.static_reaction_n,
            static_reaction_x_m: c.static_reaction_x_m,
        }
    }
}

impl From<RigidBody> for SsmlpRigidBody {
    fn from(b: RigidBody) -> Self {
        SsmlpRigidBody {
            mass_kg: b.mass_kg,
            cog_x_m: b.cog_x_m,
            cog_z_m: b.cog_z_m,
            gyradius_roll_m: b.gyradius_roll_m,
            gyradius_pitch_m: b.gyradius_pitch_m,
            gyradius_yaw_m: b.gyradius_yaw_m,
        }
    }
}

impl From<&SsmlpRigidBody> for RigidBody {
    fn from(b: &SsmlpRigidBody) -> Self {
        RigidBody {
            mass_kg: b.mass_kg,
            cog_x_m: b.cog_x_m,
            cog_z_m: b.cog_z_m,
            gyradius_roll_m: b.gyradius_roll_m,
            gyradius_pitch_m: b.gyradius_pitch_m,
            gyradius_yaw_m: b.gyradius_yaw_m,
        }
    }
}

/// Filler of the contact buffers before the condition's contacts are copied in.
pub(crate) const PLACEHOLDER: Contact = Contact {
    soil: Soil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    },
    patch: ContactPatch {
        length_m: 0.0,
        breadth_m: 0.0,
        embedment_m: 0.0,
        position: Vec3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
    },
    static_reaction_n: 0.0,
    static_reaction_x_m: 0.0,
};

/// The core condition of a C condition; its contacts go to `buf`.
pub(crate) fn condition<'a>(
    hull: &'a Hull,
    c: &SsmlpCondition,
    buf: &'a mut [Contact; MAX_CONTACTS],
) -> ssmlp_core::Result<Condition<'a>> {
    let n = c.n_contacts as usize;
    if n > MAX_CONTACTS {
        return Err(Error::invalid(Field::Count, c.n_contacts as f64));
    }
    for (b, s) in buf.iter_mut().zip(c.contacts.iter()) {
        *b = s.into();
    }
    let contacts: &'a [Contact] = buf.get(..n).unwrap_or(&[]);
    Ok(Condition {
        env: c.env.into(),
        hull,
        draft_aft_m: c.draft_aft_m,
        draft_fwd_m: c.draft_fwd_m,
        body: (&c.body).into(),
        contacts,
        reference_x_m: c.reference_x_m,
        reference_height_m: c.reference_height_m,
        multipoles: c.n_multipoles,
        roll_damping_fraction: c.roll_damping_fraction,
        extra: ExtraTerms {
            damping: c.extra_damping,
            stiffness: c.extra_stiffness,
        },
        sections: section_method(c.sections)?,
        seabed: Seabed {
            shelf_aft_x_m: c.shelf_aft_x_m,
            shelf_fwd_x_m: c.shelf_fwd_x_m,
            min_gap_m: c.min_gap_m,
        },
    })
}

fn empty_condition(env: SsmlpEnvironment) -> SsmlpCondition {
    let soil = SsmlpSoil {
        shear_modulus_pa: 0.0,
        poisson_ratio: 0.0,
        density_kg_m3: 0.0,
        hysteretic_damping: 0.0,
    };
    let contact = SsmlpContact {
        soil,
        length_m: 0.0,
        breadth_m: 0.0,
        embedment_m: 0.0,
        x_m: 0.0,
        y_m: 0.0,
        z_m: 0.0,
        static_reaction_n: 0.0,
        static_reaction_x_m: 0.0,
    };
    SsmlpCondition {
        env,
        draft_aft_m: 0.0,
        draft_fwd_m: 0.0,
        body: SsmlpRigidBody::default(),
        n_contacts: 0,
        n_multipoles: 0,
        sections: SSMLP_SECTIONS_CLOSE_FIT,
        reserved: 0,
        contacts: [contact; SSMLP_MAX_CONTACTS],
        reference_x_m: 0.0,
        reference_height_m: 0.0,
        roll_damping_fraction: 0.0,
        min_gap_m: 0.0,
        shelf_aft_x_m: 0.0,
        shelf_fwd_x_m: 0.0,
        extra_damping: [[0.0; 6]; 6],
        extra_stiffness: [[0.0; 6]; 6],
    }
}

/// Which of the (hull, condition) arguments at `hull`, `cond` holds a field: the hull's
/// geometry is the hull's, everything else the condition's.
pub(crate) fn condition_field(f: Field, hull: u32, cond: u32) -> u32 {
    match f {
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => hull,
        _ => cond,
    }
}

/// A free-floating condition of the loading at drafts `draft_aft_m`, `draft_fwd_m` (e.g. the
/// free-floating equilibrium): its rigid body, no contacts, R on the waterline at the LCG.
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_condition_floating(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    draft_aft_m: f64,
    draft_fwd_m: f64,
    out: *mut SsmlpCondition,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, loading, env, draft_aft_m, draft_fwd_m, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[arg!(hull), arg!(loading), arg!(env), arg!(out), arg!(diag)],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe { (hull.as_ref(), loading.as_ref(), ptr::read(env)) };
    let (Some(h), Some(l), Some(e)) = parts else {
        return diag.null(null!(hull, loading, env).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        (
            at::draft_aft_m,
            ssmlp_core::error::finite(Field::Draft, draft_aft_m).map(drop),
        ),
        (
            at::draft_fwd_m,
            ssmlp_core::error::finite(Field::Draft, draft_fwd_m).map(drop),
        ),
    ]) {
        return diag.fail(err, |_| k);
    }
    let r = RigidBody::from_loading(hull, &loading).and_then(|body| {
        let mut c = empty_condition(e);
        c.draft_aft_m = draft_aft_m;
        c.draft_fwd_m = draft_fwd_m;
        c.body = body.into();
        c.reference_x_m = body.cog_x_m;
        let mut buf = [PLACEHOLDER; MAX_CONTACTS];
        dynamics::validate(&condition(hull, &c, &mut buf)?)?;
        Ok(c)
    });
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => at::loading,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::Draft => at::draft_aft_m,
        _ => at::hull,
    };
    // SAFETY: `out` is non-NULL and writable.
    unsafe { finish(r, out, diag, arg) }
}

/// The grounded condition of an equilibrium (from `ssmlp_ground_equilibrium`) on `soil`:
/// the loading's rigid body, the equilibrium's waterline, one contact over the contact
/// patch carrying the reaction (two pinnacles: one square patch at each with its lever-rule
/// share), R on the waterline above the centre of ground reaction (the paper's choice).
///
/// Pointers: inputs NULL or readable; `out`, `diag` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn ssmlp_condition_grounded(
    hull: *const SsmlpHull,
    loading: *const SsmlpLoading,
    env: *const SsmlpEnvironment,
    equilibrium: *const SsmlpEquilibrium,
    soil: *const SsmlpSoil,
    out: *mut SsmlpCondition,
    diag: *mut SsmlpDiagnostics,
) -> SsmlpStatus {
    positions!(hull, loading, env, equilibrium, soil, out, diag);
    // SAFETY: addresses are only compared; `diag` is NULL or writable per the contract.
    let diag = match unsafe {
        ptr::enter(
            diag,
            &[
                arg!(hull),
                arg!(loading),
                arg!(env),
                arg!(equilibrium),
                arg!(soil),
                arg!(out),
                arg!(diag),
            ],
        )
    } {
        Ok(d) => d,
        Err(s) => return s,
    };
    // SAFETY: forwarded contract.
    let parts = unsafe {
        (
            hull.as_ref(),
            loading.as_ref(),
            ptr::read(env),
            equilibrium.as_ref(),
            ptr::read(soil),
        )
    };
    let (Some(h), Some(l), Some(e), Some(q), Some(s)) = parts else {
        return diag.null(null!(hull, loading, env, equilibrium, soil).unwrap_or(0));
    };
    if out.is_null() {
        return diag.null(at::out);
    }
    let hull = core_hull(h);
    let loading: Loading = l.into();
    let eq = equilibrium_from(q, hull);
    let soil = Soil::from(s);
    let env: ssmlp_core::environment::Environment = e.into();
    if let Some((k, err)) = first_invalid([
        (at::hull, hull.validate()),
        (at::loading, loading.validate(hull)),
        (at::env, env.validate()),
        (at::equilibrium, eq.validate()),
        (at::soil, soil.validate()),
    ]) {
        return diag.fail(err, |_| k);
    }
    let r = RigidBody::from_loading(hull, &loading).and_then(|body| {
        let (contacts, n) = Contact::from_equilibrium(&eq, soil);
        let mut c = empty_condition(e);
        c.draft_aft_m = eq.hydro.draft_aft;
        c.draft_fwd_m = eq.hydro.draft_fwd;
        c.body = body.into();
        c.n_contacts = n as u32;
        for (o, k) in c.contacts.iter_mut().zip(contacts.iter()) {
            *o = k.into();
        }
        c.reference_x_m = eq.reaction_x;
        let mut buf = contacts;
        dynamics::validate(&condition(hull, &c, &mut buf)?)?;
        Ok(c)
    });
    let arg = |f: Field| match f {
        Field::Mass | Field::CentreOfGravity => at::loading,
        Field::WaterDensity | Field::Gravity | Field::WaterDepth => at::env,
        Field::SoilShearModulus
        | Field::SoilPoissonRatio
        | Field::SoilDensity
        | Field::SoilHystereticDamping => at::soil,
        Field::StationPosition
        | Field::OffsetHeight
        | Field::HalfBreadth
        | Field::Perpendiculars
        | Field::Length => at::hull,
        _ => at::equilibrium,
    };
    // SAFETY: `out` is non-NULL and writable.
    unsafe { finish(r, out, diag, arg) }
}
