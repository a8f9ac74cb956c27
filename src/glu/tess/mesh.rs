//! The half-edge mesh the tessellator works on (Guibas–Stolfi quad-edge
//! operations, as SGI's tessellator defines them).
//!
//! Vertices, faces and half-edges live in arenas and refer to each other by
//! index. Half-edges come in pairs: `e ^ 1` is `e`'s twin (`Sym`). Every
//! kind of element is also on a circular list (vertex, face and edge
//! order decide the order of the output, so new elements go where SGI's
//! tessellator puts them). Index 0 of each arena is the list head (edges 0
//! and 1 are the edge list's head pair); [`NIL`] means "none".

/// "No element".
pub const NIL: usize = usize::MAX;

#[derive(Clone, Debug)]
pub struct Vertex {
    pub next: usize,
    pub prev: usize,
    /// One half-edge leaving this vertex.
    pub an_edge: usize,
    pub coords: [f64; 3],
    /// The projection onto the sweep plane.
    pub s: f64,
    pub t: f64,
    /// The vertex's handle in the event queue.
    pub pq_handle: i64,
    /// The program's vertex data pointer.
    pub data: usize,
}

#[derive(Clone, Debug)]
pub struct Face {
    pub next: usize,
    pub prev: usize,
    /// One half-edge with this face on its left.
    pub an_edge: usize,
    /// Links faces being collected into a fan, strip or triangle list.
    pub trail: usize,
    pub marked: bool,
    /// Inside the polygon by the winding rule.
    pub inside: bool,
}

#[derive(Clone, Debug)]
pub struct HalfEdge {
    /// The global edge list; the previous element is `sym(e).next`.
    pub next: usize,
    /// The next edge counter-clockwise around the origin.
    pub onext: usize,
    /// The next edge counter-clockwise around the left face.
    pub lnext: usize,
    pub org: usize,
    pub lface: usize,
    /// The sweep's active region whose upper edge this is.
    pub active_region: usize,
    /// How the winding number changes crossing from the right face to the left.
    pub winding: i32,
}

pub struct Mesh {
    pub v: Vec<Vertex>,
    pub f: Vec<Face>,
    pub e: Vec<HalfEdge>,
}

/// The edge list's head pair.
pub const E_HEAD: usize = 0;
pub const V_HEAD: usize = 0;
pub const F_HEAD: usize = 0;

#[inline]
pub const fn sym(e: usize) -> usize {
    e ^ 1
}

impl Default for Mesh {
    fn default() -> Self {
        Self::new()
    }
}

impl Mesh {
    pub fn new() -> Mesh {
        let v_head = Vertex {
            next: 0,
            prev: 0,
            an_edge: NIL,
            coords: [0.0; 3],
            s: 0.0,
            t: 0.0,
            pq_handle: 0,
            data: 0,
        };
        let f_head = Face {
            next: 0,
            prev: 0,
            an_edge: NIL,
            trail: NIL,
            marked: false,
            inside: false,
        };
        let head = |next| HalfEdge {
            next,
            onext: NIL,
            lnext: NIL,
            org: NIL,
            lface: NIL,
            active_region: NIL,
            winding: 0,
        };
        Mesh {
            v: vec![v_head],
            f: vec![f_head],
            e: vec![head(0), head(1)],
        }
    }

    // ---- navigation ------------------------------------------------------

    #[inline]
    pub fn org(&self, e: usize) -> usize {
        self.e[e].org
    }
    #[inline]
    pub fn dst(&self, e: usize) -> usize {
        self.e[sym(e)].org
    }
    #[inline]
    pub fn onext(&self, e: usize) -> usize {
        self.e[e].onext
    }
    #[inline]
    pub fn lnext(&self, e: usize) -> usize {
        self.e[e].lnext
    }
    #[inline]
    pub fn lface(&self, e: usize) -> usize {
        self.e[e].lface
    }
    #[inline]
    pub fn rface(&self, e: usize) -> usize {
        self.e[sym(e)].lface
    }
    #[inline]
    pub fn oprev(&self, e: usize) -> usize {
        self.e[sym(e)].lnext
    }
    #[inline]
    pub fn lprev(&self, e: usize) -> usize {
        sym(self.e[e].onext)
    }
    #[inline]
    pub fn dprev(&self, e: usize) -> usize {
        sym(self.e[e].lnext)
    }
    #[inline]
    pub fn rprev(&self, e: usize) -> usize {
        self.e[sym(e)].onext
    }
    #[inline]
    pub fn dnext(&self, e: usize) -> usize {
        sym(self.rprev(e))
    }

    /// A face is unusable for a fan or strip: outside, or already taken.
    pub fn face_taken(&self, f: usize) -> bool {
        f == NIL || !self.f[f].inside || self.f[f].marked
    }

    // ---- primitive list and ring operations ------------------------------

    /// A new edge pair, inserted in the edge list before `e_next`.
    fn new_edge_pair(&mut self, e_next: usize) -> usize {
        let e = self.e.len();
        let e_next = e_next & !1; // the first half of its pair
        let e_prev = self.e[sym(e_next)].next;
        let half = |next, onext, lnext| HalfEdge {
            next,
            onext,
            lnext,
            org: NIL,
            lface: NIL,
            active_region: NIL,
            winding: 0,
        };
        self.e.push(half(e_next, e, e + 1));
        self.e.push(half(e_prev, e + 1, e));
        self.e[sym(e_prev)].next = e;
        self.e[sym(e_next)].next = e + 1;
        e
    }

    /// Exchanges the origin rings of `a` and `b` (and so their left-face rings).
    fn ring_splice(&mut self, a: usize, b: usize) {
        let a_onext = self.e[a].onext;
        let b_onext = self.e[b].onext;
        self.e[sym(a_onext)].lnext = b;
        self.e[sym(b_onext)].lnext = a;
        self.e[a].onext = b_onext;
        self.e[b].onext = a_onext;
    }

    /// A new vertex for the origin ring of `e_orig`, listed before `v_next`.
    fn new_vertex(&mut self, e_orig: usize, v_next: usize) -> usize {
        let v = self.v.len();
        let v_prev = self.v[v_next].prev;
        self.v.push(Vertex {
            next: v_next,
            prev: v_prev,
            an_edge: e_orig,
            coords: [0.0; 3],
            s: 0.0,
            t: 0.0,
            pq_handle: 0,
            data: 0,
        });
        self.v[v_prev].next = v;
        self.v[v_next].prev = v;
        let mut e = e_orig;
        loop {
            self.e[e].org = v;
            e = self.e[e].onext;
            if e == e_orig {
                break;
            }
        }
        v
    }

    /// A new face for the left-face ring of `e_orig`, listed before `f_next`
    /// and inside when `f_next` is (a split face keeps its side).
    fn new_face(&mut self, e_orig: usize, f_next: usize) -> usize {
        let f = self.f.len();
        let f_prev = self.f[f_next].prev;
        let inside = self.f[f_next].inside;
        self.f.push(Face {
            next: f_next,
            prev: f_prev,
            an_edge: e_orig,
            trail: NIL,
            marked: false,
            inside,
        });
        self.f[f_prev].next = f;
        self.f[f_next].prev = f;
        let mut e = e_orig;
        loop {
            self.e[e].lface = f;
            e = self.e[e].lnext;
            if e == e_orig {
                break;
            }
        }
        f
    }

    fn unlink_edge_pair(&mut self, e_del: usize) {
        let e_del = e_del & !1;
        let e_next = self.e[e_del].next;
        let e_prev = self.e[sym(e_del)].next;
        self.e[sym(e_next)].next = e_prev;
        self.e[sym(e_prev)].next = e_next;
    }

    /// Removes `v_del`, giving its edges the origin `new_org`.
    fn unlink_vertex(&mut self, v_del: usize, new_org: usize) {
        let start = self.v[v_del].an_edge;
        let mut e = start;
        loop {
            self.e[e].org = new_org;
            e = self.e[e].onext;
            if e == start {
                break;
            }
        }
        let (prev, next) = (self.v[v_del].prev, self.v[v_del].next);
        self.v[next].prev = prev;
        self.v[prev].next = next;
    }

    /// Removes `f_del`, giving its edges the left face `new_face`.
    fn unlink_face(&mut self, f_del: usize, new_face: usize) {
        let start = self.f[f_del].an_edge;
        let mut e = start;
        loop {
            self.e[e].lface = new_face;
            e = self.e[e].lnext;
            if e == start {
                break;
            }
        }
        let (prev, next) = (self.f[f_del].prev, self.f[f_del].next);
        self.f[next].prev = prev;
        self.f[prev].next = next;
    }

    // ---- the mesh operations ---------------------------------------------

    /// An edge with two new vertices and one new face (a loop of its own).
    pub fn make_edge(&mut self) -> usize {
        let e = self.new_edge_pair(E_HEAD);
        self.new_vertex(e, V_HEAD);
        self.new_vertex(sym(e), V_HEAD);
        self.new_face(e, F_HEAD);
        e
    }

    /// The basic connectivity change: joins or splits the origins of
    /// `e_org` and `e_dst`, and their left faces.
    pub fn splice(&mut self, e_org: usize, e_dst: usize) {
        if e_org == e_dst {
            return;
        }
        let mut joining_vertices = false;
        let mut joining_loops = false;
        if self.org(e_dst) != self.org(e_org) {
            joining_vertices = true;
            self.unlink_vertex(self.org(e_dst), self.org(e_org));
        }
        if self.lface(e_dst) != self.lface(e_org) {
            joining_loops = true;
            self.unlink_face(self.lface(e_dst), self.lface(e_org));
        }
        self.ring_splice(e_dst, e_org);
        if !joining_vertices {
            let org = self.org(e_org);
            self.new_vertex(e_dst, org);
            self.v[org].an_edge = e_org;
        }
        if !joining_loops {
            let face = self.lface(e_org);
            self.new_face(e_dst, face);
            self.f[face].an_edge = e_org;
        }
    }

    /// Removes an edge, joining or splitting faces and removing vertices
    /// left without edges.
    pub fn delete_edge(&mut self, e_del: usize) {
        let e_sym = sym(e_del);
        let mut joining_loops = false;
        if self.lface(e_del) != self.rface(e_del) {
            joining_loops = true;
            self.unlink_face(self.lface(e_del), self.rface(e_del));
        }
        if self.onext(e_del) == e_del {
            self.unlink_vertex(self.org(e_del), NIL);
        } else {
            let rface = self.rface(e_del);
            self.f[rface].an_edge = self.oprev(e_del);
            let org = self.org(e_del);
            self.v[org].an_edge = self.onext(e_del);
            self.ring_splice(e_del, self.oprev(e_del));
            if !joining_loops {
                let lface = self.lface(e_del);
                self.new_face(e_del, lface);
            }
        }
        if self.onext(e_sym) == e_sym {
            self.unlink_vertex(self.org(e_sym), NIL);
            self.unlink_face(self.lface(e_sym), NIL);
        } else {
            let lface = self.lface(e_del);
            self.f[lface].an_edge = self.oprev(e_sym);
            let org = self.org(e_sym);
            self.v[org].an_edge = self.onext(e_sym);
            self.ring_splice(e_sym, self.oprev(e_sym));
        }
        self.unlink_edge_pair(e_del);
    }

    /// A new edge from `e_org`'s destination to a new vertex, on the same face.
    pub fn add_edge_vertex(&mut self, e_org: usize) -> usize {
        let e_new = self.new_edge_pair(e_org);
        let e_new_sym = sym(e_new);
        self.ring_splice(e_new, self.lnext(e_org));
        self.e[e_new].org = self.dst(e_org);
        let org = self.e[e_new].org;
        self.new_vertex(e_new_sym, org);
        let face = self.lface(e_org);
        self.e[e_new].lface = face;
        self.e[e_new_sym].lface = face;
        e_new
    }

    /// Splits `e_org` in two at a new vertex; returns the second half.
    pub fn split_edge(&mut self, e_org: usize) -> usize {
        let temp = self.add_edge_vertex(e_org);
        let e_new = sym(temp);
        self.ring_splice(sym(e_org), self.oprev(sym(e_org)));
        self.ring_splice(sym(e_org), e_new);
        let new_org = self.org(e_new);
        self.e[sym(e_org)].org = new_org;
        let new_dst = self.dst(e_new);
        self.v[new_dst].an_edge = sym(e_new);
        self.e[sym(e_new)].lface = self.rface(e_org);
        self.e[e_new].winding = self.e[e_org].winding;
        self.e[sym(e_new)].winding = self.e[sym(e_org)].winding;
        e_new
    }

    /// A new edge from `e_org`'s destination to `e_dst`'s origin.
    pub fn connect(&mut self, e_org: usize, e_dst: usize) -> usize {
        let e_new = self.new_edge_pair(e_org);
        let e_new_sym = sym(e_new);
        let mut joining_loops = false;
        if self.lface(e_dst) != self.lface(e_org) {
            joining_loops = true;
            self.unlink_face(self.lface(e_dst), self.lface(e_org));
        }
        self.ring_splice(e_new, self.lnext(e_org));
        self.ring_splice(e_new_sym, e_dst);
        self.e[e_new].org = self.dst(e_org);
        self.e[e_new_sym].org = self.org(e_dst);
        let face = self.lface(e_org);
        self.e[e_new].lface = face;
        self.e[e_new_sym].lface = face;
        self.f[face].an_edge = e_new_sym;
        if !joining_loops {
            self.new_face(e_new, face);
        }
        e_new
    }
}
