//! The plane sweep (Eric Veach's algorithm, as in SGI's tessellator): the
//! vertices are visited in sweep order; the edges crossing the sweep line
//! are kept sorted in a dictionary, each with the "active region" below it;
//! intersections become new vertices, and every region is classified by
//! its winding number and left monotone, ready to be cut into triangles.

use super::geom::{St, edge_eval, edge_intersect, edge_sign, l1_dist, vert_eq, vert_leq};
use super::mesh::{Mesh, NIL, sym};
use super::pq::{EventQueue, Key};
use super::{Output, WindingRule};
use crate::abi::glu::{GLU_TESS_MAX_COORD, GLU_TESS_NEED_COMBINE_CALLBACK};

/// Sentinel edges lie beyond every real coordinate.
const SENTINEL_COORD: f64 = 4.0 * GLU_TESS_MAX_COORD;

/// The region between a dictionary edge and the edge below it.
struct Region {
    /// The upper edge, directed right to left.
    e_up: usize,
    /// Its node in the dictionary.
    node_up: usize,
    winding_number: i32,
    inside: bool,
    /// One of the two edges bounding the whole sweep.
    sentinel: bool,
    /// The upper or lower edge changed: check the invariants again.
    dirty: bool,
    /// A temporary edge (from a vertex with no right-going edges) to be
    /// replaced by a better one.
    fix_upper_edge: bool,
}

/// A node of the dictionary, a sorted circular list with a head at 0.
struct Node {
    region: usize,
    next: usize,
    prev: usize,
}

pub struct Sweep<'a, 'c> {
    pub mesh: &'a mut Mesh,
    out: &'a mut Output<'c>,
    rule: WindingRule,
    regions: Vec<Region>,
    dict: Vec<Node>,
    pq: EventQueue,
    /// The vertex being swept.
    event: usize,
    /// Two edges crossed and nothing could make the intersection vertex.
    pub fatal_error: bool,
}

impl<'a, 'c> Sweep<'a, 'c> {
    pub fn new(mesh: &'a mut Mesh, out: &'a mut Output<'c>, rule: WindingRule) -> Sweep<'a, 'c> {
        Sweep {
            mesh,
            out,
            rule,
            regions: Vec::new(),
            dict: vec![Node {
                region: NIL,
                next: 0,
                prev: 0,
            }],
            pq: EventQueue::new(),
            event: NIL,
            fatal_error: false,
        }
    }

    // ---- small accessors -------------------------------------------------

    fn st(&self, v: usize) -> St {
        St {
            s: self.mesh.v[v].s,
            t: self.mesh.v[v].t,
        }
    }
    fn org(&self, e: usize) -> usize {
        self.mesh.org(e)
    }
    fn dst(&self, e: usize) -> usize {
        self.mesh.dst(e)
    }
    fn org_st(&self, e: usize) -> St {
        self.st(self.org(e))
    }
    fn dst_st(&self, e: usize) -> St {
        self.st(self.dst(e))
    }
    fn e_up(&self, r: usize) -> usize {
        self.regions[r].e_up
    }
    fn below(&self, r: usize) -> usize {
        self.dict[self.dict[self.regions[r].node_up].prev].region
    }
    fn above(&self, r: usize) -> usize {
        self.dict[self.dict[self.regions[r].node_up].next].region
    }
    fn set_dirty(&mut self, r: usize) {
        if r != NIL {
            self.regions[r].dirty = true;
        }
    }
    fn add_winding(&mut self, dst: usize, src: usize) {
        self.mesh.e[dst].winding += self.mesh.e[src].winding;
        self.mesh.e[sym(dst)].winding += self.mesh.e[sym(src)].winding;
    }

    // ---- the edge dictionary ---------------------------------------------

    /// Whether edge `e1` is at or below `e2` where they cross the sweep
    /// line (both directed right to left).
    fn edge_leq(&self, e1: usize, e2: usize) -> bool {
        let event = self.event;
        let ev = self.st(event);
        if self.dst(e1) == event {
            if self.dst(e2) == event {
                // Both end at the event: order them by slope.
                if vert_leq(self.org_st(e1), self.org_st(e2)) {
                    return edge_sign(self.dst_st(e2), self.org_st(e1), self.org_st(e2)) <= 0.0;
                }
                return edge_sign(self.dst_st(e1), self.org_st(e2), self.org_st(e1)) >= 0.0;
            }
            return edge_sign(self.dst_st(e2), ev, self.org_st(e2)) <= 0.0;
        }
        if self.dst(e2) == event {
            return edge_sign(self.dst_st(e1), ev, self.org_st(e1)) >= 0.0;
        }
        let t1 = edge_eval(self.dst_st(e1), ev, self.org_st(e1));
        let t2 = edge_eval(self.dst_st(e2), ev, self.org_st(e2));
        t1 >= t2
    }

    /// Inserts `region` below the node `node`, where its edge sorts.
    fn dict_insert_before(&mut self, mut node: usize, region: usize) -> usize {
        loop {
            node = self.dict[node].prev;
            let r = self.dict[node].region;
            if r == NIL || self.edge_leq(self.e_up(r), self.e_up(region)) {
                break;
            }
        }
        let new = self.dict.len();
        let next = self.dict[node].next;
        self.dict.push(Node {
            region,
            next,
            prev: node,
        });
        self.dict[next].prev = new;
        self.dict[node].next = new;
        new
    }

    /// The lowest region whose upper edge is at or above edge `e`.
    fn dict_search(&self, e: usize) -> usize {
        let mut node = 0;
        loop {
            node = self.dict[node].next;
            let r = self.dict[node].region;
            if r == NIL || self.edge_leq(e, self.e_up(r)) {
                return r;
            }
        }
    }

    fn delete_region(&mut self, r: usize) {
        let e = self.e_up(r);
        self.mesh.e[e].active_region = NIL;
        let node = self.regions[r].node_up;
        let (prev, next) = (self.dict[node].prev, self.dict[node].next);
        self.dict[next].prev = prev;
        self.dict[prev].next = next;
    }

    /// Replaces a temporary upper edge.
    fn fix_upper_edge(&mut self, r: usize, new_edge: usize) {
        self.mesh.delete_edge(self.e_up(r));
        self.regions[r].fix_upper_edge = false;
        self.regions[r].e_up = new_edge;
        self.mesh.e[new_edge].active_region = r;
    }

    fn top_left_region(&mut self, mut r: usize) -> usize {
        let org = self.org(self.e_up(r));
        loop {
            r = self.above(r);
            if self.org(self.e_up(r)) != org {
                break;
            }
        }
        if self.regions[r].fix_upper_edge {
            let below_up = self.e_up(self.below(r));
            let e = self.mesh.connect(sym(below_up), self.mesh.lnext(self.e_up(r)));
            self.fix_upper_edge(r, e);
            r = self.above(r);
        }
        r
    }

    fn top_right_region(&self, mut r: usize) -> usize {
        let dst = self.dst(self.e_up(r));
        loop {
            r = self.above(r);
            if self.dst(self.e_up(r)) != dst {
                return r;
            }
        }
    }

    /// A new region below `above` (wherever its edge sorts) with upper
    /// edge `e_new_up`; winding and inside are left to the caller.
    fn add_region_below(&mut self, above: usize, e_new_up: usize) -> usize {
        let r = self.regions.len();
        self.regions.push(Region {
            e_up: e_new_up,
            node_up: NIL,
            winding_number: 0,
            inside: false,
            sentinel: false,
            dirty: false,
            fix_upper_edge: false,
        });
        let node = self.dict_insert_before(self.regions[above].node_up, r);
        self.regions[r].node_up = node;
        self.mesh.e[e_new_up].active_region = r;
        r
    }

    fn is_inside(&self, n: i32) -> bool {
        self.rule.contains(n)
    }

    fn compute_winding(&mut self, r: usize) {
        let n = self.regions[self.above(r)].winding_number + self.mesh.e[self.e_up(r)].winding;
        self.regions[r].winding_number = n;
        self.regions[r].inside = self.is_inside(n);
    }

    /// Deletes a region whose chains have met, recording inside/outside on
    /// its face (which is final only now).
    fn finish_region(&mut self, r: usize) {
        let e = self.e_up(r);
        let f = self.mesh.lface(e);
        self.mesh.f[f].inside = self.regions[r].inside;
        self.mesh.f[f].an_edge = e;
        self.delete_region(r);
    }

    /// Finishes the regions between left-going edges of one vertex, from
    /// `first` down to (not including) `last` (NIL: as far as possible),
    /// relinking the mesh to the dictionary's order. Returns the lowest
    /// left-going edge.
    fn finish_left_regions(&mut self, first: usize, last: usize) -> usize {
        let mut reg_prev = first;
        let mut e_prev = self.e_up(first);
        while reg_prev != last {
            self.regions[reg_prev].fix_upper_edge = false;
            let reg = self.below(reg_prev);
            let mut e = self.e_up(reg);
            if self.org(e) != self.org(e_prev) {
                if !self.regions[reg].fix_upper_edge {
                    self.finish_region(reg_prev);
                    break;
                }
                // The temporary edge below can now be placed properly.
                e = self.mesh.connect(self.mesh.lprev(e_prev), sym(e));
                self.fix_upper_edge(reg, e);
            }
            if self.mesh.onext(e_prev) != e {
                self.mesh.splice(self.mesh.oprev(e), e);
                self.mesh.splice(e_prev, e);
            }
            self.finish_region(reg_prev);
            e_prev = self.e_up(reg);
            reg_prev = reg;
        }
        e_prev
    }

    /// Inserts the right-going edges of one vertex (CCW from `e_first` up
    /// to `e_last`) below `reg_up`, computing windings; `e_top_left` is the
    /// vertex's topmost left-going edge, or NIL.
    fn add_right_edges(&mut self, reg_up: usize, e_first: usize, e_last: usize, e_top_left: usize, clean_up: bool) {
        let mut e = e_first;
        loop {
            self.add_region_below(reg_up, sym(e));
            e = self.mesh.onext(e);
            if e == e_last {
                break;
            }
        }
        let e_top_left = if e_top_left == NIL {
            self.mesh.rprev(self.e_up(self.below(reg_up)))
        } else {
            e_top_left
        };
        let mut reg_prev = reg_up;
        let mut e_prev = e_top_left;
        let mut first_time = true;
        loop {
            let reg = self.below(reg_prev);
            let e = sym(self.e_up(reg));
            if self.org(e) != self.org(e_prev) {
                break;
            }
            if self.mesh.onext(e) != e_prev {
                self.mesh.splice(self.mesh.oprev(e), e);
                self.mesh.splice(self.mesh.oprev(e_prev), e);
            }
            let n = self.regions[reg_prev].winding_number - self.mesh.e[e].winding;
            self.regions[reg].winding_number = n;
            self.regions[reg].inside = self.is_inside(n);
            // Edges with the same slope are merged before any intersection test.
            self.regions[reg_prev].dirty = true;
            if !first_time && self.check_for_right_splice(reg_prev) {
                self.add_winding(e, e_prev);
                self.delete_region(reg_prev);
                self.mesh.delete_edge(e_prev);
            }
            first_time = false;
            reg_prev = reg;
            e_prev = e;
        }
        self.regions[reg_prev].dirty = true;
        if clean_up {
            self.walk_dirty_regions(reg_prev);
        }
    }

    // ---- new vertices: the combine callback ------------------------------

    fn call_combine(&mut self, isect: usize, data: [usize; 4], weights: [f32; 4], needed: bool) {
        let coords = self.mesh.v[isect].coords;
        let out = self.out.combine(coords, data, weights);
        self.mesh.v[isect].data = out;
        if out == 0 {
            if !needed {
                self.mesh.v[isect].data = data[0];
            } else if !self.fatal_error {
                self.out.error(GLU_TESS_NEED_COMBINE_CALLBACK);
                self.fatal_error = true;
            }
        }
    }

    /// Merges two vertices at the same place, keeping `e1`'s origin.
    fn splice_merge_vertices(&mut self, e1: usize, e2: usize) {
        let data = [self.mesh.v[self.org(e1)].data, self.mesh.v[self.org(e2)].data, 0, 0];
        self.call_combine(self.org(e1), data, [0.5, 0.5, 0.0, 0.0], false);
        self.mesh.splice(e1, e2);
    }

    /// Weights of `org` and `dst` for a point on their edge (half of the
    /// total, split by distance), added into the point's coordinates.
    fn vertex_weights(&mut self, isect: usize, org: usize, dst: usize) -> [f32; 2] {
        let t1 = l1_dist(self.st(org), self.st(isect));
        let t2 = l1_dist(self.st(dst), self.st(isect));
        let w0 = (0.5 * t2 / (t1 + t2)) as f32;
        let w1 = (0.5 * t1 / (t1 + t2)) as f32;
        let (o, d) = (self.mesh.v[org].coords, self.mesh.v[dst].coords);
        for i in 0..3 {
            self.mesh.v[isect].coords[i] += f64::from(w0) * o[i] + f64::from(w1) * d[i];
        }
        [w0, w1]
    }

    fn intersect_data(&mut self, isect: usize, org_up: usize, dst_up: usize, org_lo: usize, dst_lo: usize) {
        let d = |v: usize| self.mesh.v[v].data;
        let data = [d(org_up), d(dst_up), d(org_lo), d(dst_lo)];
        self.mesh.v[isect].coords = [0.0; 3];
        let [a, b] = self.vertex_weights(isect, org_up, dst_up);
        let [c, dd] = self.vertex_weights(isect, org_lo, dst_lo);
        self.call_combine(isect, data, [a, b, c, dd], true);
    }

    // ---- keeping the dictionary consistent -------------------------------

    /// Makes sure the leftmost of the two right endpoints (origins) of
    /// `reg_up`'s edges is on the right side of the other edge, splicing it
    /// into that edge otherwise.
    fn check_for_right_splice(&mut self, reg_up: usize) -> bool {
        let reg_lo = self.below(reg_up);
        let e_up = self.e_up(reg_up);
        let e_lo = self.e_up(reg_lo);
        if vert_leq(self.org_st(e_up), self.org_st(e_lo)) {
            if edge_sign(self.dst_st(e_lo), self.org_st(e_up), self.org_st(e_lo)) > 0.0 {
                return false;
            }
            if !vert_eq(self.org_st(e_up), self.org_st(e_lo)) {
                // Splice e_up's origin into e_lo.
                self.mesh.split_edge(sym(e_lo));
                self.mesh.splice(e_up, self.mesh.oprev(e_lo));
                self.regions[reg_up].dirty = true;
                self.regions[reg_lo].dirty = true;
            } else if self.org(e_up) != self.org(e_lo) {
                // The same place: merge, dropping e_up's origin.
                let handle = self.mesh.v[self.org(e_up)].pq_handle;
                self.pq.delete(handle);
                self.splice_merge_vertices(self.mesh.oprev(e_lo), e_up);
            }
        } else {
            if edge_sign(self.dst_st(e_up), self.org_st(e_lo), self.org_st(e_up)) < 0.0 {
                return false;
            }
            // e_lo's origin is above e_up: splice it into e_up.
            self.regions[reg_up].dirty = true;
            self.set_dirty(self.above(reg_up));
            self.mesh.split_edge(sym(e_up));
            self.mesh.splice(self.mesh.oprev(e_lo), e_up);
        }
        true
    }

    /// The same for the left endpoints (destinations).
    fn check_for_left_splice(&mut self, reg_up: usize) -> bool {
        let reg_lo = self.below(reg_up);
        let e_up = self.e_up(reg_up);
        let e_lo = self.e_up(reg_lo);
        if vert_leq(self.dst_st(e_up), self.dst_st(e_lo)) {
            if edge_sign(self.dst_st(e_up), self.dst_st(e_lo), self.org_st(e_up)) < 0.0 {
                return false;
            }
            self.regions[reg_up].dirty = true;
            self.set_dirty(self.above(reg_up));
            let e = self.mesh.split_edge(e_up);
            self.mesh.splice(sym(e_lo), e);
            let f = self.mesh.lface(e);
            self.mesh.f[f].inside = self.regions[reg_up].inside;
        } else {
            if edge_sign(self.dst_st(e_lo), self.dst_st(e_up), self.org_st(e_lo)) > 0.0 {
                return false;
            }
            self.regions[reg_up].dirty = true;
            self.regions[reg_lo].dirty = true;
            let e = self.mesh.split_edge(e_lo);
            self.mesh.splice(self.mesh.lnext(e_up), sym(e_lo));
            let f = self.mesh.rface(e);
            self.mesh.f[f].inside = self.regions[reg_up].inside;
        }
        true
    }

    fn set_st(&mut self, v: usize, p: St) {
        self.mesh.v[v].s = p.s;
        self.mesh.v[v].t = p.t;
    }

    /// Checks whether `reg_up`'s upper and lower edges cross, and if so
    /// makes the intersection vertex. True when the dirty regions were all
    /// processed by a recursive call (and `reg_up` may be gone).
    fn check_for_intersect(&mut self, mut reg_up: usize) -> bool {
        let mut reg_lo = self.below(reg_up);
        let mut e_up = self.e_up(reg_up);
        let mut e_lo = self.e_up(reg_lo);
        let (org_up, org_lo) = (self.org(e_up), self.org(e_lo));
        let (dst_up, dst_lo) = (self.dst(e_up), self.dst(e_lo));
        let event = self.event;
        let ev = self.st(event);
        let (pou, pol, pdu, pdl) = (self.st(org_up), self.st(org_lo), self.st(dst_up), self.st(dst_lo));

        if org_up == org_lo {
            return false; // the same right endpoint
        }
        let t_min_up = if pou.t <= pdu.t { pou.t } else { pdu.t };
        let t_max_lo = if pol.t >= pdl.t { pol.t } else { pdl.t };
        if t_min_up > t_max_lo {
            return false; // the t ranges do not overlap
        }
        if vert_leq(pou, pol) {
            if edge_sign(pdl, pou, pol) > 0.0 {
                return false;
            }
        } else if edge_sign(pdu, pol, pou) < 0.0 {
            return false;
        }

        let mut isect = edge_intersect(pdu, pou, pdl, pol);
        if vert_leq(isect, ev) {
            // Numerically left of the sweep line: use the event itself.
            isect = ev;
        }
        let org_min = if vert_leq(pou, pol) { pou } else { pol };
        if vert_leq(org_min, isect) {
            isect = org_min;
        }
        if vert_eq(isect, pou) || vert_eq(isect, pol) {
            // At one of the right endpoints.
            self.check_for_right_splice(reg_up);
            return false;
        }

        if (!vert_eq(pdu, ev) && edge_sign(pdu, ev, isect) >= 0.0)
            || (!vert_eq(pdl, ev) && edge_sign(pdl, ev, isect) <= 0.0)
        {
            // A new edge would pass on the wrong side of the event, through
            // rounding: splice into the event instead.
            if dst_lo == event {
                self.mesh.split_edge(sym(e_up));
                self.mesh.splice(sym(e_lo), e_up);
                reg_up = self.top_left_region(reg_up);
                e_up = self.e_up(self.below(reg_up));
                let below = self.below(reg_up);
                self.finish_left_regions(below, reg_lo);
                self.add_right_edges(reg_up, self.mesh.oprev(e_up), e_up, e_up, true);
                return true;
            }
            if dst_up == event {
                self.mesh.split_edge(sym(e_lo));
                self.mesh.splice(self.mesh.lnext(e_up), self.mesh.oprev(e_lo));
                reg_lo = reg_up;
                reg_up = self.top_right_region(reg_up);
                let e = self.mesh.rprev(self.e_up(self.below(reg_up)));
                self.regions[reg_lo].e_up = self.mesh.oprev(e_lo);
                e_lo = self.finish_left_regions(reg_lo, NIL);
                self.add_right_edges(reg_up, self.mesh.onext(e_lo), self.mesh.rprev(e_up), e, true);
                return true;
            }
            // Called from connect_right_vertex: split the offending edge
            // and leave the splicing to it.
            if edge_sign(pdu, ev, isect) >= 0.0 {
                self.set_dirty(self.above(reg_up));
                self.regions[reg_up].dirty = true;
                self.mesh.split_edge(sym(e_up));
                self.set_st(self.org(e_up), ev);
            }
            if edge_sign(pdl, ev, isect) <= 0.0 {
                self.regions[reg_up].dirty = true;
                self.regions[reg_lo].dirty = true;
                self.mesh.split_edge(sym(e_lo));
                self.set_st(self.org(e_lo), ev);
            }
            return false;
        }

        // The general case: split both edges and join them at a new vertex.
        self.mesh.split_edge(sym(e_up));
        self.mesh.split_edge(sym(e_lo));
        self.mesh.splice(self.mesh.oprev(e_lo), e_up);
        let v = self.org(e_up);
        self.set_st(v, isect);
        self.mesh.v[v].pq_handle = self.pq.insert(Key { vertex: v, at: isect });
        self.intersect_data(v, org_up, dst_up, org_lo, dst_lo);
        self.set_dirty(self.above(reg_up));
        self.regions[reg_up].dirty = true;
        self.regions[reg_lo].dirty = true;
        false
    }

    /// Restores the dictionary invariants for every dirty region, from the
    /// lowest up (more may become dirty meanwhile).
    fn walk_dirty_regions(&mut self, mut reg_up: usize) {
        let mut reg_lo = self.below(reg_up);
        loop {
            while self.regions[reg_lo].dirty {
                reg_up = reg_lo;
                reg_lo = self.below(reg_lo);
            }
            if !self.regions[reg_up].dirty {
                reg_lo = reg_up;
                reg_up = self.above(reg_up);
                if reg_up == NIL || !self.regions[reg_up].dirty {
                    return;
                }
            }
            self.regions[reg_up].dirty = false;
            let mut e_up = self.e_up(reg_up);
            let mut e_lo = self.e_up(reg_lo);

            if self.dst(e_up) != self.dst(e_lo) && self.check_for_left_splice(reg_up) {
                // A temporary edge is no longer needed.
                if self.regions[reg_lo].fix_upper_edge {
                    self.delete_region(reg_lo);
                    self.mesh.delete_edge(e_lo);
                    reg_lo = self.below(reg_up);
                    e_lo = self.e_up(reg_lo);
                } else if self.regions[reg_up].fix_upper_edge {
                    self.delete_region(reg_up);
                    self.mesh.delete_edge(e_up);
                    reg_up = self.above(reg_lo);
                    e_up = self.e_up(reg_up);
                }
            }
            if self.org(e_up) != self.org(e_lo) {
                let event = self.event;
                if self.dst(e_up) != self.dst(e_lo)
                    && !self.regions[reg_up].fix_upper_edge
                    && !self.regions[reg_lo].fix_upper_edge
                    && (self.dst(e_up) == event || self.dst(e_lo) == event)
                {
                    if self.check_for_intersect(reg_up) {
                        return;
                    }
                } else {
                    self.check_for_right_splice(reg_up);
                }
            }
            if self.org(e_up) == self.org(e_lo) && self.dst(e_up) == self.dst(e_lo) {
                // Two edges forming a loop of their own: merge them.
                self.add_winding(e_lo, e_up);
                self.delete_region(reg_up);
                self.mesh.delete_edge(e_up);
                reg_up = self.above(reg_lo);
            }
        }
    }

    /// The event has only left-going edges: connect it to the unswept part
    /// (with a temporary edge if nothing better is known yet).
    fn connect_right_vertex(&mut self, mut reg_up: usize, mut e_bottom_left: usize) {
        let mut e_top_left = self.mesh.onext(e_bottom_left);
        let reg_lo = self.below(reg_up);
        let e_up = self.e_up(reg_up);
        let e_lo = self.e_up(reg_lo);
        let mut degenerate = false;
        if self.dst(e_up) != self.dst(e_lo) {
            self.check_for_intersect(reg_up);
        }
        let ev = self.st(self.event);
        if vert_eq(self.org_st(e_up), ev) {
            self.mesh.splice(self.mesh.oprev(e_top_left), e_up);
            reg_up = self.top_left_region(reg_up);
            e_top_left = self.e_up(self.below(reg_up));
            let below = self.below(reg_up);
            self.finish_left_regions(below, reg_lo);
            degenerate = true;
        }
        if vert_eq(self.org_st(e_lo), ev) {
            self.mesh.splice(e_bottom_left, self.mesh.oprev(e_lo));
            e_bottom_left = self.finish_left_regions(reg_lo, NIL);
            degenerate = true;
        }
        if degenerate {
            self.add_right_edges(reg_up, self.mesh.onext(e_bottom_left), e_top_left, e_top_left, true);
            return;
        }
        // Connect to the nearer of the two right endpoints.
        let target = if vert_leq(self.org_st(e_lo), self.org_st(e_up)) {
            self.mesh.oprev(e_lo)
        } else {
            e_up
        };
        let e_new = self.mesh.connect(self.mesh.lprev(e_bottom_left), target);
        // No clean-up yet: e_new must be marked temporary first.
        let next = self.mesh.onext(e_new);
        self.add_right_edges(reg_up, e_new, next, next, false);
        let r = self.mesh.e[sym(e_new)].active_region;
        self.regions[r].fix_upper_edge = true;
        self.walk_dirty_regions(reg_up);
    }

    /// The event lies exactly on an already swept edge or vertex.
    fn connect_left_degenerate(&mut self, mut reg_up: usize, v_event: usize) {
        let e = self.e_up(reg_up);
        let ev = self.st(v_event);
        if vert_eq(self.org_st(e), ev) {
            // Not reachable while equal vertices are merged up front; kept
            // for completeness.
            self.splice_merge_vertices(e, self.mesh.v[v_event].an_edge);
            return;
        }
        if !vert_eq(self.dst_st(e), ev) {
            // Splice the event into the edge passing through it.
            self.mesh.split_edge(sym(e));
            if self.regions[reg_up].fix_upper_edge {
                self.mesh.delete_edge(self.mesh.onext(e));
                self.regions[reg_up].fix_upper_edge = false;
            }
            self.mesh.splice(self.mesh.v[v_event].an_edge, e);
            self.sweep_event(v_event);
            return;
        }
        // The event coincides with the swept e->Dst (also unreachable
        // while equal vertices are merged).
        reg_up = self.top_right_region(reg_up);
        let reg = self.below(reg_up);
        let mut e_top_right = sym(self.e_up(reg));
        let mut e_top_left = self.mesh.onext(e_top_right);
        let e_last = e_top_left;
        if self.regions[reg].fix_upper_edge {
            self.delete_region(reg);
            self.mesh.delete_edge(e_top_right);
            e_top_right = self.mesh.oprev(e_top_left);
        }
        self.mesh.splice(self.mesh.v[v_event].an_edge, e_top_right);
        if !vert_leq(self.dst_st(e_top_left), self.org_st(e_top_left)) {
            e_top_left = NIL;
        }
        self.add_right_edges(reg_up, self.mesh.onext(e_top_right), e_last, e_top_left, true);
    }

    /// The event has only right-going edges: connect it to the swept part
    /// when it is inside, so that regions stay monotone.
    fn connect_left_vertex(&mut self, v_event: usize) {
        let an_edge = self.mesh.v[v_event].an_edge;
        let reg_up = self.dict_search(sym(an_edge));
        if reg_up == NIL {
            return;
        }
        let reg_lo = self.below(reg_up);
        if reg_lo == NIL {
            return;
        }
        let e_up = self.e_up(reg_up);
        let e_lo = self.e_up(reg_lo);
        if edge_sign(self.dst_st(e_up), self.st(v_event), self.org_st(e_up)) == 0.0 {
            self.connect_left_degenerate(reg_up, v_event);
            return;
        }
        // Connect to the rightmost swept vertex of either chain.
        let reg = if vert_leq(self.dst_st(e_lo), self.dst_st(e_up)) {
            reg_up
        } else {
            reg_lo
        };
        if self.regions[reg_up].inside || self.regions[reg].fix_upper_edge {
            let e_new = if reg == reg_up {
                self.mesh.connect(sym(an_edge), self.mesh.lnext(e_up))
            } else {
                sym(self.mesh.connect(self.mesh.dnext(e_lo), an_edge))
            };
            if self.regions[reg].fix_upper_edge {
                self.fix_upper_edge(reg, e_new);
            } else {
                let r = self.add_region_below(reg_up, e_new);
                self.compute_winding(r);
            }
            self.sweep_event(v_event);
        } else {
            // Outside the polygon: nothing to connect.
            self.add_right_edges(reg_up, an_edge, an_edge, NIL, true);
        }
    }

    /// Processes one vertex crossing the sweep line.
    fn sweep_event(&mut self, v_event: usize) {
        self.event = v_event;
        let start = self.mesh.v[v_event].an_edge;
        let mut e = start;
        while self.mesh.e[e].active_region == NIL {
            e = self.mesh.onext(e);
            if e == start {
                // Not touching any swept edge.
                self.connect_left_vertex(v_event);
                return;
            }
        }
        // Close the regions between the left-going edges, then add the
        // right-going ones.
        let reg_up = self.top_left_region(self.mesh.e[e].active_region);
        let reg = self.below(reg_up);
        let e_top_left = self.e_up(reg);
        let e_bottom_left = self.finish_left_regions(reg, NIL);
        if self.mesh.onext(e_bottom_left) == e_top_left {
            self.connect_right_vertex(reg_up, e_bottom_left);
        } else {
            self.add_right_edges(reg_up, self.mesh.onext(e_bottom_left), e_top_left, e_top_left, true);
        }
    }

    fn add_sentinel(&mut self, t: f64) {
        let e = self.mesh.make_edge();
        let (o, d) = (self.org(e), self.dst(e));
        self.set_st(o, St { s: SENTINEL_COORD, t });
        self.set_st(d, St { s: -SENTINEL_COORD, t });
        self.event = d;
        let r = self.regions.len();
        self.regions.push(Region {
            e_up: e,
            node_up: NIL,
            winding_number: 0,
            inside: false,
            sentinel: true,
            dirty: false,
            fix_upper_edge: false,
        });
        let node = self.dict_insert_before(0, r);
        self.regions[r].node_up = node;
    }

    /// Removes zero-length edges and contours of fewer than three edges.
    fn remove_degenerate_edges(&mut self) {
        let mut e = self.mesh.e[super::mesh::E_HEAD].next;
        while e != super::mesh::E_HEAD {
            let mut e_next = self.mesh.e[e].next;
            let mut e_lnext = self.mesh.lnext(e);
            if vert_eq(self.org_st(e), self.dst_st(e)) && self.mesh.lnext(e_lnext) != e {
                self.splice_merge_vertices(e_lnext, e);
                self.mesh.delete_edge(e);
                e = e_lnext;
                e_lnext = self.mesh.lnext(e);
            }
            if self.mesh.lnext(e_lnext) == e {
                if e_lnext != e {
                    if e_lnext == e_next || e_lnext == sym(e_next) {
                        e_next = self.mesh.e[e_next].next;
                    }
                    self.mesh.delete_edge(e_lnext);
                }
                if e == e_next || e == sym(e_next) {
                    e_next = self.mesh.e[e_next].next;
                }
                self.mesh.delete_edge(e);
            }
            e = e_next;
        }
    }

    /// Removes faces of two edges left by splices of swept edges.
    fn remove_degenerate_faces(&mut self) {
        let mut f = self.mesh.f[super::mesh::F_HEAD].next;
        while f != super::mesh::F_HEAD {
            let f_next = self.mesh.f[f].next;
            let e = self.mesh.f[f].an_edge;
            if self.mesh.lnext(self.mesh.lnext(e)) == e {
                self.add_winding(self.mesh.onext(e), e);
                self.mesh.delete_edge(e);
            }
            f = f_next;
        }
    }

    /// Computes the planar arrangement of the contours and marks each face
    /// inside or outside; every inside face is left monotone.
    pub fn compute_interior(&mut self) {
        self.fatal_error = false;
        self.remove_degenerate_edges();
        let mut v = self.mesh.v[super::mesh::V_HEAD].next;
        while v != super::mesh::V_HEAD {
            let at = self.st(v);
            self.mesh.v[v].pq_handle = self.pq.insert(Key { vertex: v, at });
            v = self.mesh.v[v].next;
        }
        self.pq.init();
        self.add_sentinel(-SENTINEL_COORD);
        self.add_sentinel(SENTINEL_COORD);

        while let Some(key) = self.pq.extract_min() {
            // Vertices at exactly the same place are merged first.
            while let Some(next) = self.pq.minimum() {
                if !vert_eq(next.at, key.at) {
                    break;
                }
                let next = self.pq.extract_min().expect("the minimum just seen");
                let (a, b) = (self.mesh.v[key.vertex].an_edge, self.mesh.v[next.vertex].an_edge);
                self.splice_merge_vertices(a, b);
            }
            self.sweep_event(key.vertex);
        }
        loop {
            let r = self.dict[self.dict[0].next].region;
            if r == NIL {
                break;
            }
            debug_assert!(self.regions[r].sentinel || self.regions[r].fix_upper_edge);
            self.delete_region(r);
        }
        self.remove_degenerate_faces();
    }
}
