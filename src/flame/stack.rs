//! The shadow call stack of one core, and the tree of every stack the cores were seen in.
//!
//! Rules, per retired instruction (the decoded instruction and the pc after it):
//! - a `jal`/`jalr` whose link register `rd` is `ra` (x1) or `t0` (x5, RISC-V's alternate link
//!   register) is a call: it pushes the function at the target;
//! - a `jalr` with `rd = x0` and `rs1` = `ra` or `t0` (`ret`, `jr ra`, `c.jr ra`) is a return:
//!   it pops; a return that finds no frame to pop (a return without a call, e.g. a start-up
//!   trampoline) leaves the stack at its root, whose frame becomes the pc's function;
//! - another jump with `rd = x0` to the start of a function other than the current one is a
//!   tail call: it replaces the top frame;
//! - a trap (the pc lands on `mtvec` after an exception, which sets `mepc` to the instruction)
//!   pushes the handler's frame; `mret` pops it;
//! - an instruction outside the top frame's function (code reached by a branch or by falling
//!   through into the next symbol, which no rule above saw) re-seeds the top frame from its pc,
//!   so cycles always go to the function the instruction is in.
//!
//! Cores start with the frame of the function at their first pc (the entry symbol). The depth is
//! bounded by [`MAX_DEPTH`]: calls beyond it are counted, not stored, and shown as one `[deep]`
//! frame until as many returns came back; the tree of stacks is bounded by [`MAX_NODES`]
//! (calls that would grow it further go to `[deep]` too), so bad input cannot make memory grow
//! without bound.

use std::collections::HashMap;

/// The most frames of one stack (the root frame `core N` included).
pub const MAX_DEPTH: usize = 256;
/// The most distinct stacks kept (nodes of the tree).
pub const MAX_NODES: usize = 1 << 18;

/// A frame: a function index of [`super::symbols::Symbols`], or a special frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Frame {
    /// The root of a core's stacks.
    Core(u32),
    Function(usize),
    /// A pc in no function symbol.
    Unknown,
    /// Frames beyond the depth or tree bounds, merged.
    Deep,
}

/// One node of the tree: a stack (the path from the root to it).
#[derive(Clone, Debug)]
pub struct Node {
    pub parent: usize,
    pub frame: Frame,
    /// Cycles spent with this stack, apart from the stall causes.
    pub cycles: u64,
    /// Stall cycles per cause ([`super::STALLS`] order).
    pub stalls: [u64; super::STALLS.len()],
}

/// The tree of stacks: node 0 is an anonymous root above the cores' roots.
#[derive(Clone, Debug)]
pub struct Tree {
    pub nodes: Vec<Node>,
    children: HashMap<(usize, Frame), usize>,
}

impl Default for Tree {
    fn default() -> Self {
        Tree {
            nodes: vec![Node {
                parent: 0,
                frame: Frame::Deep,
                cycles: 0,
                stalls: [0; super::STALLS.len()],
            }],
            children: HashMap::new(),
        }
    }
}

impl Tree {
    /// The child of `parent` for `frame`, created if missing (`None`: the tree is full).
    fn child(&mut self, parent: usize, frame: Frame, force: bool) -> Option<usize> {
        if let Some(&n) = self.children.get(&(parent, frame)) {
            return Some(n);
        }
        // `[deep]` children may go past the bound: one per node at most.
        if self.nodes.len() >= MAX_NODES && !force {
            return None;
        }
        let n = self.nodes.len();
        self.nodes.push(Node {
            parent,
            frame,
            cycles: 0,
            stalls: [0; super::STALLS.len()],
        });
        self.children.insert((parent, frame), n);
        Some(n)
    }

    /// The frames from the root (below node 0) to `node`.
    pub fn path(&self, mut node: usize) -> Vec<Frame> {
        let mut out = Vec::new();
        while node != 0 {
            out.push(self.nodes[node].frame);
            node = self.nodes[node].parent;
        }
        out.reverse();
        out
    }
}

/// One core's shadow stack: the tree nodes of its frames, root first.
#[derive(Clone, Debug)]
pub struct Stack {
    nodes: Vec<usize>,
    /// Calls past the bounds not yet returned from (the top is then `[deep]`).
    deep: u64,
    deep_node: usize,
}

impl Stack {
    /// A core's stack at its start: `core N` and the function of its first pc.
    pub fn new(tree: &mut Tree, core: u32, first: Frame) -> Stack {
        let root = tree
            .child(0, Frame::Core(core), true)
            .expect("forced nodes exist");
        let top = tree.child(root, first, true).expect("forced nodes exist");
        Stack {
            nodes: vec![root, top],
            deep: 0,
            deep_node: 0,
        }
    }

    /// The node of the current stack (where cycles go).
    pub fn top(&self) -> usize {
        if self.deep > 0 {
            self.deep_node
        } else {
            *self.nodes.last().expect("a stack has its root")
        }
    }

    /// The current function frame (`None`: inside `[deep]`).
    pub fn top_frame(&self, tree: &Tree) -> Option<Frame> {
        (self.deep == 0).then(|| tree.nodes[self.top()].frame)
    }

    pub fn depth(&self) -> usize {
        self.nodes.len()
    }

    /// A call (or a trap) into `frame`.
    pub fn push(&mut self, tree: &mut Tree, frame: Frame) {
        if self.deep == 0 && self.nodes.len() < MAX_DEPTH {
            if let Some(n) = tree.child(self.top(), frame, false) {
                self.nodes.push(n);
                return;
            }
        }
        if self.deep == 0 {
            self.deep_node = tree
                .child(self.top(), Frame::Deep, true)
                .expect("forced nodes exist");
        }
        self.deep += 1;
    }

    /// A return (or `mret`) to code in `frame`.
    pub fn pop(&mut self, tree: &mut Tree, frame: Frame) {
        if self.deep > 0 {
            self.deep -= 1;
            return;
        }
        // Keep the root (`core N`) and the bottom function: a return past it re-seeds it.
        if self.nodes.len() > 2 {
            self.nodes.pop();
        }
        self.reseed(tree, frame);
    }

    /// Make the top frame `frame` (a tail call, or code outside the top frame's function).
    pub fn reseed(&mut self, tree: &mut Tree, frame: Frame) {
        if self.deep > 0 || tree.nodes[self.top()].frame == frame {
            return;
        }
        let parent = self.nodes[self.nodes.len() - 2];
        match tree.child(parent, frame, false) {
            Some(n) => *self.nodes.last_mut().expect("a stack has its root") = n,
            None => {
                // The tree is full: the new frame is shown as `[deep]` until it returns.
                self.deep_node = tree
                    .child(parent, Frame::Deep, true)
                    .expect("forced nodes exist");
                *self.nodes.last_mut().expect("a stack has its root") = self.deep_node;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deep_recursion_is_bounded_and_unwinds() {
        let mut tree = Tree::default();
        let mut s = Stack::new(&mut tree, 0, Frame::Function(0));
        for _ in 0..10_000 {
            s.push(&mut tree, Frame::Function(1));
        }
        assert_eq!(s.depth(), MAX_DEPTH);
        assert_eq!(tree.nodes[s.top()].frame, Frame::Deep);
        assert_eq!(s.top_frame(&tree), None);
        assert!(tree.nodes.len() <= MAX_DEPTH + 2);
        for _ in 0..10_000 {
            s.pop(&mut tree, Frame::Function(1));
        }
        // Back at the bottom function (the last return re-seeds it from the pc).
        assert_eq!(s.depth(), 2);
        s.pop(&mut tree, Frame::Function(7));
        assert_eq!(
            (s.depth(), s.top_frame(&tree)),
            (2, Some(Frame::Function(7)))
        );
    }

    #[test]
    fn the_tree_is_bounded_whatever_the_calls() {
        let mut tree = Tree::default();
        let mut s = Stack::new(&mut tree, 0, Frame::Function(0));
        // Distinct call paths: every push a new function, returns in between.
        for k in 0..(2 * MAX_NODES) {
            s.push(&mut tree, Frame::Function(k + 1));
            s.pop(&mut tree, Frame::Function(0));
        }
        assert!(tree.nodes.len() <= MAX_NODES + 2, "{}", tree.nodes.len());
    }
}
