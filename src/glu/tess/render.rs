//! From monotone regions to GL primitives: each inside face is cut into
//! triangles, and the triangles are grouped greedily into the longest fans
//! and strips (or, with an edge-flag callback, listed one by one with the
//! boundary edges flagged), in SGI's order.

use super::Output;
use super::geom::{St, edge_sign, vert_leq};
use super::mesh::{E_HEAD, F_HEAD, Mesh, NIL, sym};
use crate::abi::gl::{GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES};

fn st(mesh: &Mesh, v: usize) -> St {
    St {
        s: mesh.v[v].s,
        t: mesh.v[v].t,
    }
}

/// Cuts one monotone face into triangles, walking its two chains from the
/// rightmost vertex leftwards.
fn tessellate_mono_region(mesh: &mut Mesh, face: usize) {
    let org = |m: &Mesh, e: usize| st(m, m.org(e));
    let dst = |m: &Mesh, e: usize| st(m, m.dst(e));
    let goes_left = |m: &Mesh, e: usize| vert_leq(dst(m, e), org(m, e));
    let goes_right = |m: &Mesh, e: usize| vert_leq(org(m, e), dst(m, e));

    let mut up = mesh.f[face].an_edge;
    while vert_leq(dst(mesh, up), org(mesh, up)) {
        up = mesh.lprev(up);
    }
    while vert_leq(org(mesh, up), dst(mesh, up)) {
        up = mesh.lnext(up);
    }
    let mut lo = mesh.lprev(up);
    while mesh.lnext(up) != lo {
        if vert_leq(dst(mesh, up), org(mesh, lo)) {
            // up's destination is leftmost: triangles from lo's origin.
            while mesh.lnext(lo) != up && {
                let ln = mesh.lnext(lo);
                goes_left(mesh, ln) || edge_sign(org(mesh, lo), dst(mesh, lo), dst(mesh, ln)) <= 0.0
            } {
                lo = sym(mesh.connect(mesh.lnext(lo), lo));
            }
            lo = mesh.lprev(lo);
        } else {
            // lo's origin is leftmost: triangles from up's destination.
            while mesh.lnext(lo) != up && {
                let lp = mesh.lprev(up);
                goes_right(mesh, lp) || edge_sign(dst(mesh, up), org(mesh, up), org(mesh, lp)) >= 0.0
            } {
                up = sym(mesh.connect(up, mesh.lprev(up)));
            }
            up = mesh.lnext(up);
        }
    }
    // What is left is a fan from the leftmost vertex.
    while mesh.lnext(mesh.lnext(lo)) != up {
        lo = sym(mesh.connect(mesh.lnext(lo), lo));
    }
}

/// Triangulates every inside face (new triangles are listed before the
/// face they came from, so the walk does not revisit them).
pub fn tessellate_interior(mesh: &mut Mesh) {
    let mut f = mesh.f[F_HEAD].next;
    while f != F_HEAD {
        let next = mesh.f[f].next;
        if mesh.f[f].inside {
            tessellate_mono_region(mesh, f);
        }
        f = next;
    }
}

/// For boundary-only output: keeps just the edges between inside and
/// outside, with winding `value` on their inside.
pub fn keep_only_boundary(mesh: &mut Mesh, value: i32) {
    let mut e = mesh.e[E_HEAD].next;
    while e != E_HEAD {
        let next = mesh.e[e].next;
        let (l, r) = (mesh.lface(e), mesh.rface(e));
        if mesh.f[r].inside != mesh.f[l].inside {
            mesh.e[e].winding = if mesh.f[l].inside { value } else { -value };
        } else {
            mesh.delete_edge(e);
        }
        e = next;
    }
}

/// Each inside face as a line loop.
pub fn render_boundary(mesh: &Mesh, out: &mut Output<'_>) {
    let mut f = mesh.f[F_HEAD].next;
    while f != F_HEAD {
        if mesh.f[f].inside {
            out.begin(GL_LINE_LOOP);
            let start = mesh.f[f].an_edge;
            let mut e = start;
            loop {
                out.vertex(mesh.v[mesh.org(e)].data);
                e = mesh.lnext(e);
                if e == start {
                    break;
                }
            }
            out.end();
        }
        f = mesh.f[f].next;
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Group {
    Triangle,
    Fan,
    Strip,
}

/// A candidate primitive: its kind, size in triangles and first edge.
#[derive(Clone, Copy)]
struct Candidate {
    group: Group,
    size: usize,
    start: usize,
}

fn mark_trail(mesh: &mut Mesh, f: usize, trail: &mut usize) {
    mesh.f[f].trail = *trail;
    *trail = f;
    mesh.f[f].marked = true;
}

fn free_trail(mesh: &mut Mesh, mut trail: usize) {
    while trail != NIL {
        mesh.f[trail].marked = false;
        trail = mesh.f[trail].trail;
    }
}

/// The largest fan of untaken faces around `e_orig`'s origin.
fn maximum_fan(mesh: &mut Mesh, e_orig: usize) -> Candidate {
    let mut size = 0;
    let mut trail = NIL;
    let mut e = e_orig;
    while !mesh.face_taken(mesh.lface(e)) {
        mark_trail(mesh, mesh.lface(e), &mut trail);
        size += 1;
        e = mesh.onext(e);
    }
    e = e_orig;
    while !mesh.face_taken(mesh.rface(e)) {
        mark_trail(mesh, mesh.rface(e), &mut trail);
        size += 1;
        e = mesh.oprev(e);
    }
    free_trail(mesh, trail);
    Candidate {
        group: Group::Fan,
        size,
        start: e,
    }
}

/// The largest strip through `e_orig`'s face, starting so that every
/// triangle keeps its counter-clockwise order.
fn maximum_strip(mesh: &mut Mesh, e_orig: usize) -> Candidate {
    let mut trail = NIL;
    let (mut tail_size, mut head_size) = (0usize, 0usize);

    let mut e = e_orig;
    while !mesh.face_taken(mesh.lface(e)) {
        mark_trail(mesh, mesh.lface(e), &mut trail);
        tail_size += 1;
        e = mesh.dprev(e);
        if mesh.face_taken(mesh.lface(e)) {
            break;
        }
        mark_trail(mesh, mesh.lface(e), &mut trail);
        tail_size += 1;
        e = mesh.onext(e);
    }
    let e_tail = e;

    e = e_orig;
    while !mesh.face_taken(mesh.rface(e)) {
        mark_trail(mesh, mesh.rface(e), &mut trail);
        head_size += 1;
        e = mesh.oprev(e);
        if mesh.face_taken(mesh.rface(e)) {
            break;
        }
        mark_trail(mesh, mesh.rface(e), &mut trail);
        head_size += 1;
        e = mesh.dnext(e);
    }
    let e_head = e;

    let mut size = tail_size + head_size;
    let start = if tail_size % 2 == 0 {
        sym(e_tail)
    } else if head_size % 2 == 0 {
        e_head
    } else {
        // Both sides odd: drop one triangle, keeping e_orig's face.
        size -= 1;
        mesh.onext(e_head)
    };
    free_trail(mesh, trail);
    Candidate {
        group: Group::Strip,
        size,
        start,
    }
}

fn render_fan(mesh: &mut Mesh, out: &mut Output<'_>, mut e: usize) {
    out.begin(GL_TRIANGLE_FAN);
    out.vertex(mesh.v[mesh.org(e)].data);
    out.vertex(mesh.v[mesh.dst(e)].data);
    while !mesh.face_taken(mesh.lface(e)) {
        let f = mesh.lface(e);
        mesh.f[f].marked = true;
        e = mesh.onext(e);
        out.vertex(mesh.v[mesh.dst(e)].data);
    }
    out.end();
}

fn render_strip(mesh: &mut Mesh, out: &mut Output<'_>, mut e: usize) {
    out.begin(GL_TRIANGLE_STRIP);
    out.vertex(mesh.v[mesh.org(e)].data);
    out.vertex(mesh.v[mesh.dst(e)].data);
    while !mesh.face_taken(mesh.lface(e)) {
        let f = mesh.lface(e);
        mesh.f[f].marked = true;
        e = mesh.dprev(e);
        out.vertex(mesh.v[mesh.org(e)].data);
        if mesh.face_taken(mesh.lface(e)) {
            break;
        }
        let f = mesh.lface(e);
        mesh.f[f].marked = true;
        e = mesh.onext(e);
        out.vertex(mesh.v[mesh.dst(e)].data);
    }
    out.end();
}

/// The separate triangles, in one GL_TRIANGLES (most recent first), with
/// an edge flag before each run of boundary or interior edges.
fn render_lonely_triangles(mesh: &Mesh, out: &mut Output<'_>, mut f: usize, flag_boundary: bool) {
    out.begin(GL_TRIANGLES);
    let mut edge_state: Option<bool> = None;
    while f != NIL {
        let start = mesh.f[f].an_edge;
        let mut e = start;
        loop {
            if flag_boundary {
                let boundary = !mesh.f[mesh.rface(e)].inside;
                if edge_state != Some(boundary) {
                    edge_state = Some(boundary);
                    out.edge_flag(boundary);
                }
            }
            out.vertex(mesh.v[mesh.org(e)].data);
            e = mesh.lnext(e);
            if e == start {
                break;
            }
        }
        f = mesh.f[f].trail;
    }
    out.end();
}

/// Renders every inside triangle: for each face not yet drawn, the largest
/// of the three fans and three strips through it, else a lone triangle.
pub fn render_mesh(mesh: &mut Mesh, out: &mut Output<'_>, flag_boundary: bool) {
    let mut lonely = NIL;
    let mut f = mesh.f[F_HEAD].next;
    while f != F_HEAD {
        mesh.f[f].marked = false;
        f = mesh.f[f].next;
    }
    f = mesh.f[F_HEAD].next;
    while f != F_HEAD {
        if mesh.f[f].inside && !mesh.f[f].marked {
            let e = mesh.f[f].an_edge;
            let mut best = Candidate {
                group: Group::Triangle,
                size: 1,
                start: e,
            };
            if !flag_boundary {
                let (next, prev) = (mesh.lnext(e), mesh.lprev(e));
                for c in [
                    maximum_fan(mesh, e),
                    maximum_fan(mesh, next),
                    maximum_fan(mesh, prev),
                    maximum_strip(mesh, e),
                    maximum_strip(mesh, next),
                    maximum_strip(mesh, prev),
                ] {
                    if c.size > best.size {
                        best = c;
                    }
                }
            }
            match best.group {
                Group::Triangle => {
                    let face = mesh.lface(best.start);
                    mark_trail(mesh, face, &mut lonely);
                }
                Group::Fan => render_fan(mesh, out, best.start),
                Group::Strip => render_strip(mesh, out, best.start),
            }
        }
        f = mesh.f[f].next;
    }
    if lonely != NIL {
        render_lonely_triangles(mesh, out, lonely, flag_boundary);
    }
}
