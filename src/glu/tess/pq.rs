//! The event queue: vertices in sweep order (SGI's two-part priority
//! queue, reproduced exactly because the order of equal vertices decides
//! which one survives a merge).
//!
//! The input vertices are sorted once, by a randomized quicksort with a
//! fixed seed; vertices created during the sweep go into a binary heap.
//! Handles of sorted keys are negative, heap handles positive.

use super::geom::{St, vert_leq};

/// A key: a vertex index, with its position for comparisons.
#[derive(Clone, Copy, Debug)]
pub struct Key {
    pub vertex: usize,
    pub at: St,
}

fn leq(a: Key, b: Key) -> bool {
    vert_leq(a.at, b.at)
}

/// A binary heap with stable handles (slot 0 of both arrays unused).
struct Heap {
    /// Heap position → handle.
    nodes: Vec<usize>,
    /// Handle → key (None once free) and heap position (or next free handle).
    keys: Vec<Option<Key>>,
    positions: Vec<usize>,
    size: usize,
    free_list: usize,
}

impl Heap {
    fn new() -> Heap {
        // Node 1 points at an empty handle, so that the minimum of an empty
        // heap is "none".
        Heap {
            nodes: vec![0, 1],
            keys: vec![None, None],
            positions: vec![0, 0],
            size: 0,
            free_list: 0,
        }
    }

    fn key(&self, node: usize) -> Option<Key> {
        self.keys[self.nodes[node]]
    }

    fn both_leq(a: Option<Key>, b: Option<Key>) -> bool {
        match (a, b) {
            (Some(a), Some(b)) => leq(a, b),
            // Only reached past the end of the heap, where C compares
            // stale entries; the result is then not used.
            _ => true,
        }
    }

    fn float_down(&mut self, mut curr: usize) {
        let h_curr = self.nodes[curr];
        loop {
            let mut child = curr << 1;
            if child < self.size && Self::both_leq(self.key(child + 1), self.key(child)) {
                child += 1;
            }
            if child > self.size || Self::both_leq(self.keys[h_curr], self.key(child)) {
                self.nodes[curr] = h_curr;
                self.positions[h_curr] = curr;
                return;
            }
            let h_child = self.nodes[child];
            self.nodes[curr] = h_child;
            self.positions[h_child] = curr;
            curr = child;
        }
    }

    fn float_up(&mut self, mut curr: usize) {
        let h_curr = self.nodes[curr];
        loop {
            let parent = curr >> 1;
            let h_parent = self.nodes[parent];
            if parent == 0 || Self::both_leq(self.keys[h_parent], self.keys[h_curr]) {
                self.nodes[curr] = h_curr;
                self.positions[h_curr] = curr;
                return;
            }
            self.nodes[curr] = h_parent;
            self.positions[h_parent] = curr;
            curr = parent;
        }
    }

    fn insert(&mut self, key: Key) -> usize {
        self.size += 1;
        let curr = self.size;
        while self.nodes.len() <= curr + 1 {
            self.nodes.push(0);
        }
        let free = if self.free_list == 0 {
            curr
        } else {
            let f = self.free_list;
            self.free_list = self.positions[f];
            f
        };
        while self.keys.len() <= free {
            self.keys.push(None);
            self.positions.push(0);
        }
        self.nodes[curr] = free;
        self.positions[free] = curr;
        self.keys[free] = Some(key);
        self.float_up(curr);
        free
    }

    fn minimum(&self) -> Option<Key> {
        self.key(1)
    }

    fn is_empty(&self) -> bool {
        self.size == 0
    }

    fn extract_min(&mut self) -> Option<Key> {
        let h_min = self.nodes[1];
        let min = self.keys[h_min];
        if self.size > 0 {
            self.nodes[1] = self.nodes[self.size];
            let h = self.nodes[1];
            self.positions[h] = 1;
            self.keys[h_min] = None;
            self.positions[h_min] = self.free_list;
            self.free_list = h_min;
            self.size -= 1;
            if self.size > 0 {
                self.float_down(1);
            }
        }
        min
    }

    fn delete(&mut self, h_curr: usize) {
        let curr = self.positions[h_curr];
        self.nodes[curr] = self.nodes[self.size];
        let h = self.nodes[curr];
        self.positions[h] = curr;
        self.size -= 1;
        if curr <= self.size {
            if curr <= 1 || Self::both_leq(self.key(curr >> 1), self.key(curr)) {
                self.float_down(curr);
            } else {
                self.float_up(curr);
            }
        }
        self.keys[h_curr] = None;
        self.positions[h_curr] = self.free_list;
        self.free_list = h_curr;
    }
}

pub struct EventQueue {
    heap: Heap,
    /// The input keys (None once deleted).
    keys: Vec<Option<Key>>,
    /// Indices into `keys`, sorted so that the minimum is last.
    order: Vec<usize>,
    /// How many entries of `order` are still live.
    size: usize,
    initialized: bool,
}

impl Default for EventQueue {
    fn default() -> Self {
        Self::new()
    }
}

impl EventQueue {
    pub fn new() -> EventQueue {
        EventQueue {
            heap: Heap::new(),
            keys: Vec::new(),
            order: Vec::new(),
            size: 0,
            initialized: false,
        }
    }

    pub fn insert(&mut self, key: Key) -> i64 {
        if self.initialized {
            return self.heap.insert(key) as i64;
        }
        self.keys.push(Some(key));
        self.size = self.keys.len();
        -(self.keys.len() as i64)
    }

    fn sorted_key(&self, i: usize) -> Key {
        self.keys[self.order[i]].expect("a live sorted key")
    }

    /// Sorts the input keys in descending order (SGI's quicksort with the
    /// same seed and partitioning, then insertion sort for short runs).
    pub fn init(&mut self) {
        let n = self.keys.len();
        self.order = (0..n).collect();
        let keys = &self.keys;
        let k = |i: usize| keys[i].expect("no deletions before init");
        let gt = |a: usize, b: usize| !leq(k(a), k(b));
        let lt = |a: usize, b: usize| !leq(k(b), k(a));
        let order = &mut self.order;
        let mut seed: u64 = 2016473283;
        let mut stack: Vec<(isize, isize)> = vec![(0, n as isize - 1)];
        while let Some((mut p, mut r)) = stack.pop() {
            while r > p + 10 {
                seed = seed.wrapping_mul(1539415821).wrapping_add(1);
                let pick = p + (seed % ((r - p + 1) as u64)) as isize;
                order.swap(pick as usize, p as usize);
                let piv = order[p as usize];
                let mut i = p - 1;
                let mut j = r + 1;
                loop {
                    loop {
                        i += 1;
                        if !gt(order[i as usize], piv) {
                            break;
                        }
                    }
                    loop {
                        j -= 1;
                        if !lt(order[j as usize], piv) {
                            break;
                        }
                    }
                    order.swap(i as usize, j as usize);
                    if i >= j {
                        break;
                    }
                }
                order.swap(i as usize, j as usize); // undo the last swap
                if i - p < r - j {
                    stack.push((j + 1, r));
                    r = i - 1;
                } else {
                    stack.push((p, i - 1));
                    p = j + 1;
                }
            }
            let mut i = p + 1;
            while i <= r {
                let piv = order[i as usize];
                let mut j = i;
                while j > p && lt(order[(j - 1) as usize], piv) {
                    order[j as usize] = order[(j - 1) as usize];
                    j -= 1;
                }
                order[j as usize] = piv;
                i += 1;
            }
        }
        self.size = n;
        self.initialized = true;
    }

    pub fn minimum(&self) -> Option<Key> {
        if self.size == 0 {
            return self.heap.minimum();
        }
        let sort_min = self.sorted_key(self.size - 1);
        if !self.heap.is_empty() {
            let heap_min = self.heap.minimum().expect("a non-empty heap");
            if leq(heap_min, sort_min) {
                return Some(heap_min);
            }
        }
        Some(sort_min)
    }

    pub fn extract_min(&mut self) -> Option<Key> {
        if self.size == 0 {
            return self.heap.extract_min();
        }
        let sort_min = self.sorted_key(self.size - 1);
        if !self.heap.is_empty() {
            let heap_min = self.heap.minimum().expect("a non-empty heap");
            if leq(heap_min, sort_min) {
                return self.heap.extract_min();
            }
        }
        self.size -= 1;
        self.skip_deleted();
        Some(sort_min)
    }

    fn skip_deleted(&mut self) {
        while self.size > 0 && self.keys[self.order[self.size - 1]].is_none() {
            self.size -= 1;
        }
    }

    pub fn delete(&mut self, handle: i64) {
        if handle >= 0 {
            self.heap.delete(handle as usize);
            return;
        }
        let i = (-(handle + 1)) as usize;
        self.keys[i] = None;
        self.skip_deleted();
    }
}
