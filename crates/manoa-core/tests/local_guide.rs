//! GuidePath: interim start and end points.

use manoa_core::local::GuidePath;

#[test]
fn switches_within_tolerance_or_past_the_end() {
    let mut g = GuidePath::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]], 0.3).unwrap();
    assert_eq!(g.index(), 0);
    assert!(!g.update([2.0, 0.5]));
    assert!(g.update([4.5, -1.0])); // passed the end of segment 0 without coming close
    assert_eq!(g.segment(), ([4.0, 0.0], [4.0, 4.0]));
    assert!(g.update([3.9, 3.8]));
    assert_eq!(g.index(), 2);
    assert!(g.is_last());
    // the last pair is never left
    assert!(!g.update([-5.0, 4.0]));
    assert_eq!(g.final_goal(), [0.0, 4.0]);
}

#[test]
fn straight_and_degenerate_guides() {
    let g = GuidePath::straight([1.0, 1.0], [5.0, 5.0], 0.5);
    assert_eq!(g.segment(), ([1.0, 1.0], [5.0, 5.0]));
    assert!(g.is_last());
    let d = GuidePath::new(vec![[1.0, 1.0], [1.0, 1.0]], 0.5).unwrap();
    assert_eq!(d.nodes().len(), 2);
    assert!(GuidePath::new(vec![], 0.5).is_err());
    assert!(GuidePath::new(vec![[0.0, f64::NAN]], 0.5).is_err());
}
