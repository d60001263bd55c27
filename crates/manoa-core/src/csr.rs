//! Items grouped by bucket in one counting pass (compressed sparse rows), the layout of the
//! spatial indexes (`sim::spatial`, the tangent search's circles, `optimal`'s candidates).

/// `(start, ids)` for the items whose buckets are `of` (item `k` in bucket `of[k]`, every
/// bucket below `buckets`): the items of bucket `b` are `ids[start[b]..start[b + 1]]`, in
/// ascending order, each numbered `first + k`.
pub(crate) fn group_by_bucket(of: &[usize], buckets: usize, first: u32) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; buckets + 1];
    for &b in of {
        start[b + 1] += 1;
    }
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut fill = start.clone();
    let mut ids = vec![0u32; of.len()];
    for (k, &b) in of.iter().enumerate() {
        ids[fill[b] as usize] = first + k as u32;
        fill[b] += 1;
    }
    (start, ids)
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_item_is_in_its_bucket_in_order() {
        let of = [2usize, 0, 2, 1, 0, 2];
        let (start, ids) = super::group_by_bucket(&of, 4, 10);
        assert_eq!(start, vec![0, 2, 3, 6, 6]);
        assert_eq!(ids, vec![11, 14, 13, 10, 12, 15]);
    }
}
