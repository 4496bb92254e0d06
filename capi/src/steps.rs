//! Internal: the generic bodies of the steps, one per step for every variant's storage type.

use super::*;

pub(crate) unsafe fn motion<S: CSet>(
    set: *const S,
    begin: u32,
    end: u32,
    inc: *const MclOdomIncrement,
    noise: *const MclMotionNoise,
    key: MclRngKey,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(begin, end, s.n())?;
    let inc = inc.as_ref().ok_or(MCL_ERR_NULL)?;
    let noise = noise.as_ref().ok_or(MCL_ERR_NULL)?;
    let inc = OdomIncrement {
        forward: inc.forward,
        lateral: inc.lateral,
        rotation: inc.rotation,
    };
    let noise = MotionNoise {
        sigma_forward: noise.sigma_forward,
        sigma_lateral: noise.sigma_lateral,
        sigma_rotation: noise.sigma_rotation,
    };
    let rng = step_rng(key);
    let first = r.start;
    with_window!(s, r, |w| kernels::motion::predict(
        &mut w, first, &inc, &noise, &rng
    ));
    Ok(())
}

pub(crate) unsafe fn observation<S: CSet, M: CMap>(
    set: *const S,
    begin: u32,
    end: u32,
    map: *const M,
    beams: *const MclGridBeam,
    n_beams: u32,
    model: *const MclObservationModel,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(begin, end, s.n())?;
    let map = map_view(map)?;
    let model = model.as_ref().ok_or(MCL_ERR_NULL)?;
    let model = ObservationModel {
        sigma_obs: model.sigma_obs,
        scale: model.scale,
    };
    let beams = beams_ref(beams, n_beams)?;
    with_window!(s, r, |w| kernels::observation::weigh(
        &mut w, &map, beams, &model
    ));
    Ok(())
}

pub(crate) unsafe fn resampling_block_sums<S: CSet>(
    set: *const S,
    block_begin: u32,
    block_end: u32,
    prefix: *mut f32,
    prefix_len: u32,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let nb = kernels::partition::block_count(s.n());
    if prefix.is_null() {
        return Err(MCL_ERR_NULL);
    }
    if prefix_len as usize != nb + 1 {
        return Err(MCL_ERR_LENGTH);
    }
    let b = check_range(block_begin, block_end, nb)?;
    // Only this call's entries: other cores write theirs at the same time.
    let out = from_raw_parts_mut(prefix.add(b.start), b.len());
    with_read!(s, |f| kernels::resampling::block_sums(&f, b, out));
    Ok(())
}

pub(crate) unsafe fn draw<S: CSet>(
    front: *const S,
    back: *const S,
    plan: *const MclPlan,
    prefix: *const f32,
    prefix_len: u32,
    begin: u32,
    end: u32,
    by_source: bool,
) -> Result<(), i32> {
    let f = set_ref(front)?;
    let b = set_ref(back)?;
    let n = f.n();
    if b.n() != n {
        return Err(MCL_ERR_LENGTH);
    }
    let plan = plan_of(plan.as_ref().ok_or(MCL_ERR_NULL)?, n)?;
    let prefix = prefix_ref(prefix, prefix_len, n)?;
    if by_source {
        let blocks = check_range(begin, end, kernels::partition::block_count(n))?;
        let slots = plan.slots_for_blocks(prefix, &blocks);
        if slots.end > n {
            return Err(MCL_ERR_PLAN);
        }
        with_read!(f, |src| with_window!(b, slots, |dst| {
            kernels::resampling::draw_by_source(&src, &plan, prefix, blocks, &mut dst)
        }));
    } else {
        let slots = check_range(begin, end, n)?;
        with_read!(f, |src| with_window!(b, slots.clone(), |dst| {
            kernels::resampling::draw_by_destination(&src, &plan, prefix, slots, &mut dst)
        }));
    }
    Ok(())
}

pub(crate) unsafe fn pose_block_sums<S: CSet>(
    set: *const S,
    block_begin: u32,
    block_end: u32,
    sums: *mut MclPoseSums,
    sums_len: u32,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let nb = kernels::partition::block_count(s.n());
    if sums.is_null() {
        return Err(MCL_ERR_NULL);
    }
    if sums_len as usize != nb {
        return Err(MCL_ERR_LENGTH);
    }
    let b = check_range(block_begin, block_end, nb)?;
    let out = from_raw_parts_mut(sums.add(b.start).cast::<PoseSums>(), b.len());
    with_read!(s, |f| kernels::pose::block_pose_sums(&f, b, out));
    Ok(())
}

pub(crate) unsafe fn init_gaussian<S: CSet>(
    set: *const S,
    begin: u32,
    end: u32,
    key: MclRngKey,
    mean: *const MclPose,
    sigma_xy: f32,
    sigma_yaw: f32,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(begin, end, s.n())?;
    let m = mean.as_ref().ok_or(MCL_ERR_NULL)?;
    let mean = Pose {
        x: m.x,
        y: m.y,
        yaw: m.yaw,
    };
    let rng = step_rng(key);
    let first = r.start;
    with_window!(s, r, |w| kernels::init::gaussian(
        &mut w, first, &rng, mean, sigma_xy, sigma_yaw
    ));
    Ok(())
}

pub(crate) unsafe fn init_uniform<S: CSet>(
    set: *const S,
    begin: u32,
    end: u32,
    key: MclRngKey,
    x0: f32,
    x1: f32,
    y0: f32,
    y1: f32,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(begin, end, s.n())?;
    let rng = step_rng(key);
    let first = r.start;
    with_window!(s, r, |w| kernels::init::uniform(
        &mut w,
        first,
        &rng,
        (x0, x1),
        (y0, y1)
    ));
    Ok(())
}

pub(crate) unsafe fn distance_transform<C: DistanceCell>(
    grid: *const u8,
    geometry_: *const MclGridGeometry,
    r_max: f32,
    out: *mut C,
    out_len: u32,
    scratch: *mut u32,
    scratch_len: u32,
) -> Result<(), i32> {
    if grid.is_null() || out.is_null() || scratch.is_null() {
        return Err(MCL_ERR_NULL);
    }
    let g = geometry(geometry_.as_ref().ok_or(MCL_ERR_NULL)?)?;
    let grid = OccupancyGrid::new(g, from_raw_parts(grid, g.cells())).map_err(|_| MCL_ERR_MAP)?;
    let out = from_raw_parts_mut(out, out_len as usize);
    let scratch = from_raw_parts_mut(scratch, scratch_len as usize);
    kernels::edt::distance_transform(&grid, r_max, out, scratch)
        .map(|_| ())
        .map_err(|e| match e {
            kernels::map::MapError::WrongLength(..) => MCL_ERR_LENGTH,
            _ => MCL_ERR_MAP,
        })
}

pub(crate) unsafe fn observation_model<M: CMap>(
    sigma_obs: f32,
    map: *const M,
    out: *mut MclObservationModel,
) -> Result<(), i32> {
    let map = map_view(map)?;
    let out = out.as_mut().ok_or(MCL_ERR_NULL)?;
    let m = ObservationModel::new(sigma_obs, &map);
    *out = MclObservationModel {
        sigma_obs: m.sigma_obs,
        scale: m.scale,
    };
    Ok(())
}

pub(crate) unsafe fn observation_robust<S: CSet, M: CMap>(
    set: *const S,
    begin: u32,
    end: u32,
    map: *const M,
    beams: *const MclGridBeam,
    n_beams: u32,
    costs: *const MclRobustCostMap,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(begin, end, s.n())?;
    let map = map_view(map)?;
    let costs = cost_map_view(costs, &map)?;
    let beams = beams_ref(beams, n_beams)?;
    with_window!(s, r, |w| kernels::robust::weigh(&mut w, &costs, beams));
    Ok(())
}

pub(crate) unsafe fn robust_cost_map_fill<M: CMap>(
    model: *const MclRobustTableModel,
    map: *const M,
    begin: u32,
    end: u32,
    out: *mut u8,
    out_len: u32,
) -> Result<(), i32> {
    let map = map_view(map)?;
    let model = table_model::<M::C>(model, map.r_max())?;
    if out.is_null() {
        return Err(MCL_ERR_NULL);
    }
    let n = CostMap::storage_len(map.geometry());
    if out_len as usize != n {
        return Err(MCL_ERR_LENGTH);
    }
    let r = check_range(begin, end, n)?;
    // Only this call's cells: other cores fill theirs at the same time.
    let cells = from_raw_parts_mut(out.add(r.start), r.len());
    kernels::robust::cost_map_fill(&model, &map, r.start, cells);
    Ok(())
}

pub(crate) unsafe fn robust_table_spec<M: CMap>(
    sigma: f32,
    rand_density: f32,
    map: *const M,
    out: *mut MclRobustTableSpec,
) -> Result<(), i32> {
    let map = map_view(map)?;
    let out = out.as_mut().ok_or(MCL_ERR_NULL)?;
    let positive = |v: f32| v > 0.0 && v.is_finite();
    if !positive(sigma) || !positive(rand_density) {
        return Err(MCL_ERR_PARAM);
    }
    *out = TableSpec::new(sigma, rand_density, &map).into();
    Ok(())
}

pub(crate) unsafe fn robust_table_fill<C: TableCell>(
    spec: *const MclRobustTableSpec,
    begin: u32,
    end: u32,
    table: *mut u8,
    table_len: u32,
) -> Result<(), i32> {
    let spec = TableSpec::from(spec.as_ref().ok_or(MCL_ERR_NULL)?);
    table_len_ok::<C>(table, table_len)?;
    let r = check_range(begin, end, C::TABLE_LEN)?;
    if spec.lo != C::index_base(spec.r_max) {
        return Err(MCL_ERR_PARAM);
    }
    // Only this call's entries: other cores fill theirs at the same time.
    let out = from_raw_parts_mut(table.add(r.start), r.len());
    kernels::robust::fill::<C>(&spec, r.start, out);
    Ok(())
}

pub(crate) unsafe fn recovery_inject<S: CSet, M: CMap>(
    set: *const S,
    slot_begin: u32,
    slot_end: u32,
    p_inject: f32,
    key: MclRngKey,
    map: *const M,
) -> Result<(), i32> {
    let s = set_ref(set)?;
    let r = check_range(slot_begin, slot_end, s.n())?;
    let map = map_view(map)?;
    let rng = step_rng(key);
    let first = r.start;
    with_window!(s, r, |w| kernels::recovery::inject(
        &mut w, first, p_inject, &rng, &map
    ));
    Ok(())
}
