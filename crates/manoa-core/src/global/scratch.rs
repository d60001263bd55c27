//! Per-thread search buffers reused between queries (no per-query allocation of full-size
//! arrays): generation-stamped node states and a heap.

use std::collections::BinaryHeap;

/// No parent.
pub(crate) const NONE: u32 = u32::MAX;

/// Per-node search state, valid only when `stamp` is the current generation's.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct NodeState {
    /// Cost from the start.
    pub g: f64,
    /// The node's parent ([`NONE`] for none).
    pub parent: u32,
    /// `2·gen` = open (g, parent valid), `2·gen + 1` = closed, anything else = unseen.
    pub stamp: u32,
}

/// Buffers reused between queries on one thread; `H` is the heap's entry type.
#[derive(Debug)]
pub(crate) struct Scratch<H> {
    generation: u32,
    nodes: Vec<NodeState>,
    heap: Vec<H>,
}

impl<H> Default for Scratch<H> {
    fn default() -> Self {
        Scratch {
            generation: 0,
            nodes: Vec::new(),
            heap: Vec::new(),
        }
    }
}

impl<H: Ord> Scratch<H> {
    /// Starts a query over `n` nodes: every node unseen, the heap empty.
    pub fn query(&mut self, n: usize) -> Query<'_, H> {
        if self.nodes.len() < n {
            self.nodes.resize(n, NodeState::default());
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 || self.generation >= u32::MAX / 2 - 1 {
            self.nodes.iter_mut().for_each(|s| s.stamp = 0);
            self.generation = 1;
        }
        let mut spare = std::mem::take(&mut self.heap);
        spare.clear();
        let open = 2 * self.generation;
        Query {
            open,
            closed: open + 1,
            nodes: &mut self.nodes[..n],
            heap: BinaryHeap::from(spare),
            spare: &mut self.heap,
        }
    }
}

/// One query's view of the buffers; gives the heap's storage back when dropped.
pub(crate) struct Query<'a, H: Ord> {
    /// The stamp of open nodes.
    pub open: u32,
    /// The stamp of closed nodes.
    pub closed: u32,
    /// Node states (valid when stamped `open` or `closed`).
    pub nodes: &'a mut [NodeState],
    /// The open list.
    pub heap: BinaryHeap<H>,
    spare: &'a mut Vec<H>,
}

impl<H: Ord> Query<'_, H> {
    /// Opens `node` with cost `g` from `parent` unless it is closed or already open with a cost
    /// ≤ `g`; `entry(g)` makes its heap entry (called only then).
    #[inline(always)]
    pub fn relax(&mut self, node: usize, g: f64, parent: u32, entry: impl FnOnce(f64) -> H) {
        let st = self.nodes[node];
        if st.stamp != self.closed && (st.stamp != self.open || g < st.g) {
            self.nodes[node] = NodeState {
                g,
                parent,
                stamp: self.open,
            };
            self.heap.push(entry(g));
        }
    }

    /// Pops the best open node, skipping stale entries, and closes it; `node(entry)` reads an
    /// entry's node.
    #[inline(always)]
    pub fn pop(&mut self, node: impl Fn(&H) -> u32) -> Option<(u32, NodeState)> {
        while let Some(e) = self.heap.pop() {
            let u = node(&e);
            let st = self.nodes[u as usize];
            if st.stamp == self.closed {
                continue; // a stale entry: the node's best entry (never larger f) came first
            }
            self.nodes[u as usize].stamp = self.closed;
            return Some((u, st));
        }
        None
    }
}

impl<H: Ord> Drop for Query<'_, H> {
    fn drop(&mut self) {
        let mut v = std::mem::take(&mut self.heap).into_vec();
        v.clear();
        *self.spare = v;
    }
}

/// Runs `f` with this thread's buffers in `key` (fresh ones if they are in use).
pub(crate) fn with_scratch<H: Ord + 'static, R>(
    key: &'static std::thread::LocalKey<std::cell::RefCell<Scratch<H>>>,
    f: impl FnOnce(&mut Scratch<H>) -> R,
) -> R {
    key.with(|cell| match cell.try_borrow_mut() {
        Ok(mut sc) => f(&mut sc),
        Err(_) => f(&mut Scratch::default()),
    })
}
