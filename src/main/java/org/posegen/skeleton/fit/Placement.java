package org.posegen.skeleton.fit;

import java.util.List;

/**
 * Places the 20 joints on one working mask, in cell coordinates, with a confidence per joint.
 * The medial paths from the top of the head to each hand and foot share the neck and the torso;
 * where the two leg paths part is the pelvis region, where an arm path leaves them the shoulder
 * region. The torso is what remains of the silhouette after an opening (erosion then dilation by
 * a disc wider than any limb but narrower than the torso): each limb joins the body where its path
 * leaves that torso, and its root joint sits one limb half width back inside ({@link Roots}). Along
 * each limb the half widths between cells ({@link Trace#width}) find the wrist (the narrowest point
 * before a hand that widens again) and the path's shape
 * finds the ankle, elbow and knee (the bend); on a straight limb they go where a person's
 * proportions put them, with a lower confidence ({@link Head} places the chin and the top of the
 * head). Limb joints then move across onto the limb's centre line ({@link CentreLine}). Limbs the
 * silhouette does not show apart (a hand on the hip, an arm along the body, legs together) are cut
 * free by {@link Cuts} and the fit runs again; the joints a cut makes up get a low confidence.
 * Cell coordinates; one instance per fit, not shared between threads.
 */
final class Placement {
    final double[] joints = new double[2 * Biped.JOINT_COUNT];
    final double[] confidence = new double[Biped.JOINT_COUNT];

    /** The shoulder line's and the hips' usual depth below the top of the head, as fractions of the height. */
    static final double SHOULDERS = 0.26, HIPS = SHOULDERS + 0.31;
    /** An arm's usual length (shoulder to the tip of the hand) and half width, as fractions of the height. */
    static final double ARM = 0.31, ARM_HALF = 0.028;
    /** At most this many fits, each with the cuts the one before asked for. */
    private static final int PASSES = 4;

    final WorkMask m;
    private final float[] inside;
    private final double top, height;
    private final Cuts.Plan plan;
    private final boolean mayCut;
    /** The mask before any cut (a wrist where a hand on the hip rejoins the body is centred on it, not on the cut). */
    private final WorkMask drawn;
    private final boolean[] loopArm = new boolean[2];
    /** By side: the hand of a loop arm was found drawn over the body ({@link HandOnBody}); its wrist is not moved onto a centre line. */
    private final boolean[] handOnBody = new boolean[2];
    /** The drawing's lines (an arm over the body shows only there). */
    private final Ink ink;

    private Placement(WorkMask m, WorkMask drawn, Ink ink, float[] inside, double top, double height, Cuts.Plan plan, boolean mayCut) {
        this.drawn = drawn;
        this.ink = ink;
        this.m = m;
        this.inside = inside;
        this.top = top;
        this.height = height;
        this.plan = plan;
        this.mayCut = mayCut;
    }

    /**
     * Fits, opening the loops of hands on hips first; when a pass finds an arm or the legs that the
     * silhouette does not show apart, it is cut free ({@link Cuts}) and the fit runs again.
     *
     * @throws FitException when the silhouette is not a biped
     */
    static Placement fit(WorkMask m0, Ink ink) {
        int top = m0.h, bottom = -1;
        for (int i = 0; i < m0.in.length; i++) {
            if (m0.in[i]) {
                top = Math.min(top, i / m0.w);
                bottom = Math.max(bottom, i / m0.w);
            }
        }
        double height = bottom - top + 1;
        Cuts.Plan plan = new Cuts.Plan(m0.in.length);
        if (bottom >= 0) {
            Cuts.loops(m0, top, height, plan);
        }
        for (int pass = 0; ; pass++) {
            WorkMask m = plan.any() ? m0.cut(plan.all()) : m0;
            float[] inside = DistanceTransform.inside(m.in, m.w, m.h);
            Geodesics g = new Geodesics(m, inside);
            try {
                List<Extremities.End> ends = Extremities.find(m, inside, g, height);
                Extremities.Ends e = Extremities.match(ends, m, top, height);
                Placement p = new Placement(m, m0, ink, inside, top, height, plan, pass < PASSES - 1);
                p.place(g, e, ends.size());
                return p;
            } catch (Cuts.Needed n) {
                plan.passes++; // the pass added its cut to the plan
            }
        }
    }

    private void place(Geodesics g, Extremities.Ends e, int found) {
        int[] pred = new int[m.in.length];
        g.medialTree(e.head(), null, pred);
        int[] legL = Geodesics.pathTo(pred, e.footL());
        if (e.footR() < 0) {
            Cuts.legs(m, plan.cells, e.footL() % m.w + 0.5, e.footL() / m.w, top + HIPS * height);
            plan.legs = true;
            plan.legsFrom = e.footL() / m.w;
            needCut(new Trace(legL, m, inside), "no recognisable biped: one foot found, the legs are not apart");
        }
        int[] legR = Geodesics.pathTo(pred, e.footR());
        int[] armL = e.handL() < 0 ? null : Geodesics.pathTo(pred, e.handL());
        int[] armR = e.handR() < 0 ? null : Geodesics.pathTo(pred, e.handR());
        int jp = common(legL, legR);
        int jaL = armL == null ? -1 : Math.max(common(armL, legL), common(armL, legR));
        int jaR = armR == null ? -1 : Math.max(common(armR, legL), common(armR, legR));
        if (jaL < 0 && jaR < 0) { // no arm: the shoulders at their usual depth
            jaL = 0;
            while (jaL < jp - 2 && legL[jaL] / m.w < top + SHOULDERS * height) {
                jaL++;
            }
            jaR = jaL;
        }
        jaL = jaL < 0 ? jaR : jaL;
        jaR = jaR < 0 ? jaL : jaR;
        Trace spine = new Trace(java.util.Arrays.copyOf(legL, Math.max(2, jp)), m, inside);
        // The torso: the widest part of the spine path between the arms' and the legs' parting.
        int t0 = Math.min(Math.min(jaL, jaR), jp - 1), t1 = Math.max(t0, jp - 1);
        int torsoIdx = t0;
        for (int i = t0; i <= t1; i++) {
            if (spine.r[i] >= spine.r[torsoIdx]) {
                torsoIdx = i;
            }
        }
        double rTorso = spine.r[torsoIdx];
        Trace aL = armL == null ? null : new Trace(java.util.Arrays.copyOfRange(armL, Math.max(0, jaL - 1), armL.length), m, inside);
        Trace aR = armR == null ? null : new Trace(java.util.Arrays.copyOfRange(armR, Math.max(0, jaR - 1), armR.length), m, inside);
        Trace lL = new Trace(java.util.Arrays.copyOfRange(legL, Math.max(0, jp - 1), legL.length), m, inside);
        Trace lR = new Trace(java.util.Arrays.copyOfRange(legR, Math.max(0, jp - 1), legR.length), m, inside);
        Trace[] limbs = {aL, aR, lL, lR};
        double[] rLimb = new double[4], wLimb = new double[4]; // the cells' own half widths, and between cells
        double rMax = 0, wMax = 0;
        for (int i = 0; i < 4; i++) {
            Trace t = limbs[i];
            if (t != null) {
                rLimb[i] = t.medianWidth(0.35 * t.length(), 0.75 * t.length());
                wLimb[i] = t.medianSubWidth(0.35 * t.length(), 0.75 * t.length());
                rMax = Math.max(rMax, rLimb[i]);
                wMax = Math.max(wMax, wLimb[i]);
            }
        }
        double rOpen = Math.min(0.85 * rTorso, Math.max(0.6 * rTorso, 1.3 * rMax));
        double wTorso = spine.width(torsoIdx), wOpen = Math.min(0.85 * wTorso, Math.max(0.6 * wTorso, 1.3 * wMax));
        boolean[] torso = BodyShape.torso(m, inside, rOpen, spine.cells[torsoIdx]);
        int[] rootJoint = {4, 8, 12, 16};
        double[] cellExit = new double[4], exit = new double[4];
        boolean[] outsideTorso = new boolean[4];
        for (int i = 0; i < 4; i++) {
            Trace t = limbs[i];
            if (t == null) {
                continue;
            }
            int last = -1;
            for (int k = 0; k < t.size(); k++) {
                if (torso[t.cells[k]]) {
                    last = k;
                }
            }
            outsideTorso[i] = last < 0;
            cellExit[i] = last < 0 ? 0 : t.s[last];
            exit[i] = last < 0 ? 0 : TorsoExit.arc(m, inside, torso, wOpen, t, last);
            double clear = (rTorso - rLimb[i]) / rTorso;
            confidence[rootJoint[i]] = last < 0 ? 0.3 : clamp(0.3 + clear);
        }
        double crotch = BodyShape.crotch(m, lL, lR);
        // the decisions about cuts see the whole-cell exits, the joints are placed at those between cells
        Roots cell = new Roots(m, limbs, cellExit, outsideTorso, rLimb, crotch), sub = new Roots(m, limbs, exit, outsideTorso, wLimb, crotch);
        for (int i = 0; i < 2; i++) { // a shoulder far above where its arm leaves the body is a guess (an arm cut free has its own rule)
            confidence[rootJoint[i]] *= plan.alongBody[i] ? 1 : 1 - 0.5 * evidence(sub.raised[i], 3, 0.5);
        }
        double[][] roots = sub.at;
        double[] rootArc = sub.arc;
        for (int i = 0; i < 2; i++) { // an arm cut free along the body: its shoulder an arm half width inside the outline
            double edge = plan.alongBody[i] && roots[i] != null ? Cuts.outermost(m, (int) roots[i][1], 2 * i - 1, spine.x[0]) : Double.NaN;
            roots[i] = Double.isNaN(edge) ? roots[i] : new double[]{edge - (2 * i - 1) * rLimb[i], roots[i][1]};
        }
        for (int i = 0; i < 4; i++) {
            if (roots[i] != null) {
                set(rootJoint[i], roots[i]);
            }
        }
        cutTouchingLimbs(limbs, cell.at, cell.arc, rLimb, rTorso, spine, crotch);
        for (int side = 0; side < 2; side++) {
            loopArm[side] = BodyShape.nearLoopCut(m, limbs[side], plan.loops);
            if (loopArm[side]) {
                placeLoopArm(limbs[side], rootArc[side], rLimb[side], 4 + 4 * side);
            } else {
                placeArm(limbs[side], rootArc[side], rLimb[side], 4 + 4 * side);
                if (plan.alongBody[side]) {
                    overBody(limbs[side], rootArc[side], rLimb[side], 4 + 4 * side, 1 - 2 * side);
                }
            }
            placeLeg(limbs[2 + side], rootArc[2 + side], 12 + 4 * side);
        }
        for (int i = 0; i < 4; i++) {
            int r = rootJoint[i];
            double maxHalf = 2 * rLimb[i] + 2;
            centre(m, r + 1, r, r + 2, maxHalf);
            if (i >= 2 || !handOnBody[i]) {
                centre(i < 2 && loopArm[i] ? drawn : m, r + 2, r + 1, i < 2 ? r + 3 : r + 2, i < 2 ? maxHalf : 1.6 * rLimb[i] + 1);
            }
        }
        for (int side = 0; side < 2; side++) { // what a cut made up is unsure
            if (plan.alongBody[side]) {
                cap(4 + 4 * side, 0.6, 0.3, 0.3, 0.3);
            }
            if (plan.legs) {
                double[] most = {0.45, 0.35, 0.45, 0.5}; // the joints along the cut; below it the silhouette shows the legs apart
                for (int k = 0; k < 4; k++) {
                    confidence[12 + 4 * side + k] = joints[2 * (12 + 4 * side + k) + 1] < plan.legsFrom ? Math.min(confidence[12 + 4 * side + k], most[k])
                            : confidence[12 + 4 * side + k];
                }
            }
        }
        set(0, mid(roots[2], roots[3]));
        confidence[0] = Math.min(confidence[12], confidence[16]);
        set(1, mid(roots[0], roots[1]));
        confidence[1] = Math.min(confidence[4], confidence[8]);
        Head head = Head.place(m, spine, Math.min(jaL, jaR), new double[]{joints[2], joints[3]});
        set(2, head.chin());
        set(3, head.top());
        confidence[2] = head.chinConfidence();
        confidence[3] = head.topConfidence();
        double spread = found > 5 ? 0.9 : 1.0; // extra limb ends: the matching had choices
        for (int j = 0; j < confidence.length; j++) {
            confidence[j] = clamp(confidence[j] * spread);
        }
    }



    /**
     * Arms and legs the silhouette does not show apart are cut free for the next pass: an arm not
     * found, or not standing out as a limb, along the body below the shoulder line (the other
     * arm's, or at its usual depth); legs parting far below where the hips usually are, from the top
     * of their gap up to there. A leg that is no limb is refused.
     */
    private void cutTouchingLimbs(Trace[] limbs, double[][] roots, double[] rootArc, double[] rLimb, double rTorso, Trace spine,
            double crotch) {
        String why = null;
        double shoulderY = 0, rArm = 0, good = 0;
        boolean[] bad = new boolean[2];
        for (int i = 0; i < 2; i++) {
            String w = limbs[i] == null ? "no recognisable biped: no arm found on the picture's " + (i == 0 ? "left" : "right")
                    + " of the head" : Double.isNaN(plan.elbowOver[i]) ? notALimb(i, limbs[i], rootArc[i], rLimb[i], rTorso) : null;
            bad[i] = w != null;
            why = w != null ? w : why;
            if (w == null) {
                shoulderY += roots[i][1];
                rArm += rLimb[i];
                good++;
            }
        }
        shoulderY = good > 0 ? shoulderY / good : top + SHOULDERS * height;
        rArm = good > 0 ? rArm / good : ARM_HALF * height;
        if (why != null) {
            double[] neck = BodyShape.pointAtHeight(spine, shoulderY);
            double xMid = neck == null ? spine.x[0] : neck[0];
            for (int i = 0; i < 2; i++) {
                if (bad[i]) {
                    double hand = HandBump.end(m, 2 * i - 1, xMid, shoulderY, height, rArm); // else an arm's usual length
                    plan.alongBody(m, i, xMid, shoulderY + 2.5 * rArm, Double.isNaN(hand) ? shoulderY + ARM * height : hand, 2 * rArm);
                }
            }
            needCut(spine, why);
        }
        double hips = Double.isNaN(plan.hiddenHips) ? shoulderY + (HIPS - SHOULDERS) * height : plan.hiddenHips;
        double hipY = (roots[2][1] + roots[3][1]) / 2;
        if (hipY > hips + 0.08 * height) {
            Trace l = limbs[2], r = limbs[3];
            boolean gap = !Double.isNaN(crotch);
            double from = gap ? crotch + 0.5 : Math.max(l.y[l.size() - 1], r.y[r.size() - 1]);
            double x = gap ? BodyShape.gapMiddle(m, l, r, crotch) : (l.x[l.size() - 1] + r.x[r.size() - 1]) / 2;
            plan.hiddenHips = HiddenHips.hips(m, ink, l, r, x, from, shoulderY, height, 0.5 * (rLimb[2] + rLimb[3]));
            Cuts.legs(m, plan.cells, x, from, (Double.isNaN(plan.hiddenHips) ? hips : plan.hiddenHips) + 0.5 * (rLimb[2] + rLimb[3]));
            plan.legs = true;
            plan.legsFrom = from;
            needCut(spine, "no recognisable biped: the legs part " + Math.round(100 * (hipY - hips) / height)
                    + "% of the height below where hips are");
        }
        for (int i = 2; i < 4; i++) {
            String w = notALimb(i, limbs[i], rootArc[i], rLimb[i], rTorso);
            if (w != null) {
                throw new FitException(w);
            }
        }
    }


    /**
     * Asks for another pass with the cuts added, when one is left and the silhouette shows a head on
     * a neck above a wider body (so a disc or a square is not cut into a biped).
     */
    private void needCut(Trace spine, String why) {
        if (!mayCut || !BodyShape.showsNeck(spine, height)) {
            throw new FitException(why);
        }
        throw new Cuts.Needed(why);
    }


    /** Why limb {@code i} (arms 0, 1, legs 2, 3) is not a limb, or null: a biped's limbs stand out from a wider body and are longer than wide. */
    private String notALimb(int i, Trace t, double rootArc, double rLimb, double rTorso) {
        String[] names = {"left arm", "right arm", "left leg", "right leg"};
        double len = t.length() - rootArc;
        double minLen = i >= 2 ? 0.2 * height : BodyShape.nearLoopCut(m, t, plan.loops) ? 0.06 * height : 0.12 * height; // a loop shows an arm apart
        if (len < minLen || len < 3 * rLimb || rLimb > 0.8 * rTorso) {
            return "no recognisable biped: the " + names[i] + " found is not a limb ("
                    + Math.round(100 * len / height) + "% of the height long, " + Math.round(100 * 2 * rLimb / height)
                    + "% wide, against a body " + Math.round(100 * 2 * rTorso / height) + "% wide)";
        }
        return null;
    }

    private void placeArm(Trace t, double s0, double r, int j) {
        double sT = Cuts.armEnd(t, plan.alongAt[(j - 4) / 4], r);
        confidence[j + 3] = 0.9;
        double len = sT - s0;
        double a = sT - 0.45 * len, b = sT - 0.03 * height;
        int ia = t.indexAt(a), ib = Math.max(ia, t.indexAt(b)), widest = ia;
        for (int i = ia; i < t.size(); i++) {
            widest = t.width(i) > t.width(widest) ? i : widest;
        }
        ib = Math.min(ib, widest); // not past the hand's widest point, into its tapering tip
        double rMin = Double.MAX_VALUE;
        for (int i = ia; i <= ib; i++) {
            rMin = Math.min(rMin, t.width(i));
        }
        int iw = ia; // the narrowest point nearest the hand (a forearm of even width narrows nowhere in particular)
        for (int i = ia; i <= ib; i++) {
            if (t.width(i) <= rMin * 1.08 + 0.3) {
                iw = i;
            }
        }
        double after = 0;
        for (int i = iw; i < t.size(); i++) {
            after = Math.max(after, t.width(i));
        }
        // a hand widening by 25% shows the wrist; around that, the narrowing and the proportion are
        // blended, so that a sub-cell change of the outline moves the wrist a little, not by a jump
        double shown = iw > ia && iw < ib ? evidence(after / Math.max(1e-9, t.width(iw)), 1.25, 0.1) : 0;
        // the narrow cells nearest the hand, weighted (a cell fades in and out of the narrow ones
        // and of the last ones, so the point moves smoothly with the outline)
        double tol = rMin * 0.08 + 0.3, sum = 0, weight = 0;
        for (int i = ia; i <= ib; i++) {
            double narrow = clamp(1.5 - (t.width(i) - rMin) / tol);
            double wt = narrow * Math.exp(t.s[i] - t.s[iw]);
            sum += wt * t.s[i];
            weight += wt;
        }
        double narrowArc = weight > 0 ? sum / weight : t.s[iw];
        double sW = shown * narrowArc + (1 - shown) * (sT - 0.07 * height);
        confidence[j + 2] = shown * clamp(0.5 + (after / t.width(iw) - 1.25)) + (1 - shown) * 0.4;
        set(j + 2, t.pointAt(sW));
        set(j + 3, Tips.farthestFrom(m, height, t.pointAt(sW), t, t.length()));
        placeMiddle(t, s0, sW, 0.52, j + 1);
    }


    /** An arm cut free along the body whose forearm the drawing's lines show over the body ({@link ArmOverBody}). */
    private void overBody(Trace t, double s0, double r, int j, int inward) {
        ArmOverBody.Found f = ArmOverBody.find(drawn, ink, t, s0, r, height, inward); // the cut along the body crosses the forearm
        int side = (j - 4) / 4;
        double[] at = plan.alongAt[side];
        if (f != null && Double.isNaN(plan.elbowOver[side]) && mayCut && t.y[t.size() - 1] > f.elbow()[1] + 2 * r) {
            plan.elbowOver[side] = f.elbow()[1]; // the strip below the elbow is no arm: cut along the body to the elbow only
            plan.alongBody(drawn, side, at[0], at[1], f.elbow()[1] + r, at[2]);
            throw new Cuts.Needed("the forearm lies over the body");
        }
        if (f != null) {
            set(j + 1, f.elbow());
            set(j + 2, f.wrist());
            set(j + 3, f.tip());
        }
    }

    /**
     * An arm making a loop with the body: the elbow at the bend, the wrist and tip where the arm
     * rejoins the body or, when the drawing shows it there, in the hand over the body ({@link LoopArm}).
     */
    private void placeLoopArm(Trace t, double s0, double r, int j) {
        double sE = Math.max(s0, t.length() - r);
        placeMiddle(t, s0, sE, 0.52, j + 1);
        LoopArm.Hand w = LoopArm.wristAndTip(m, drawn, ink, plan.loopEnds, t, new double[]{joints[2 * (j + 1)], joints[2 * (j + 1) + 1]},
                sE, r, height);
        set(j + 2, w.wrist());
        set(j + 3, w.tip());
        handOnBody[(j - 4) / 4] = w.drawn();
        confidence[j + 2] = w.wristConfidence();
        confidence[j + 3] = w.tipConfidence();
    }

    private void placeLeg(Trace t, double s0, int j) {
        double sT = t.length();
        confidence[j + 3] = 0.9;
        int i0 = t.indexAt(s0), iT = t.size() - 1;
        int from = t.indexAt(s0 + 0.55 * (sT - s0));
        double[] f = t.farthestFromChord(i0, iT, from, iT);
        int ia = (int) f[0];
        double shown = ia > from && ia < iT ? evidence(f[1], 0.025 * height, 0.008 * height) : 0;
        // the ankle at the corner where the lower leg's line meets the foot's (when it is inside)
        double[] corner = shown > 0 ? t.corner(t.s[from], f[2], sT - t.medianWidth(f[2], sT), 3 + 0.25 * t.r[ia]) : null;
        if (corner != null && !inside(corner)) {
            corner = null;
        }
        double bendArc = corner == null ? f[2] : corner[2], propArc = sT - 0.06 * height;
        double sA = shown * bendArc + (1 - shown) * propArc;
        confidence[j + 2] = shown * clamp(0.5 + f[1] / (0.05 * height)) + (1 - shown) * 0.4;
        double[] bend = corner == null ? t.pointAt(bendArc) : corner, prop = t.pointAt(propArc);
        double[] ankle = {shown * bend[0] + (1 - shown) * prop[0], shown * bend[1] + (1 - shown) * prop[1]};
        set(j + 2, ankle);
        set(j + 3, Tips.farthestFrom(m, height, ankle, t, sT));
        placeMiddle(t, s0, sA, 0.5, j + 1);
    }

    /** Elbow or knee: at the bend of the path between its neighbours, else at the proportion. */
    private void placeMiddle(Trace t, double s0, double s1, double ratio, int j) {
        int i0 = t.indexAt(s0), i1 = t.indexAt(s1);
        double chord = Math.hypot(t.x[i1] - t.x[i0], t.y[i1] - t.y[i0]);
        double[] f = t.farthestFromChord(i0, i1, i0, i1);
        boolean cut = j < 12 ? plan.alongBody[(j - 5) / 4] : plan.legs; // the path along a cut bends where the cut does
        double shown = i1 - i0 > 2 && !cut ? evidence(f[1], 0.1 * chord, 0.03 * chord) : 0;
        double[] bend = t.pointAt(f[2]), prop = j < 12 // an arm from its shoulder
                ? BodyShape.fromShoulder(new double[]{joints[2 * j - 2], joints[2 * j - 1]}, t, s0, s1, ratio, height)
                : t.pointAt(s0 + ratio * (s1 - s0));
        set(j, new double[]{shown * bend[0] + (1 - shown) * prop[0], shown * bend[1] + (1 - shown) * prop[1]});
        // an elbow on an upper arm the body hides (from the shoulder, past where the path leaves it) is made up
        // a straight leg's knee half way is where a person puts it (thigh and shin about as long: no
        // knee placed so on the test set is 3 % off); an arm bends more often at the elbow
        double byProportion = j < 12 ? 0.45 : 0.6;
        confidence[j] = (shown * clamp(0.5 + f[1] / (0.2 * chord)) + (1 - shown) * byProportion) * (prop.length > 2 ? 1 - 0.3 * prop[2] : 1);
    }

    /**
     * How many cells of path {@code a} (from its start) run along path {@code b}: one more than the
     * last index of {@code a} that lies within a fraction of the local half width of some cell of
     * {@code b} (two medial paths through the same limb may take neighbouring cells).
     */
    private int common(int[] a, int[] b) {
        int last = 0;
        for (int i = 0; i < a.length; i++) {
            double ax = a[i] % m.w, ay = a[i] / m.w;
            double tol = Math.max(1.5, 0.35 * inside[a[i]]);
            double tol2 = tol * tol;
            for (int c : b) {
                double dx = c % m.w - ax, dy = c / m.w - ay;
                if (dx * dx + dy * dy <= tol2) {
                    last = i;
                    break;
                }
            }
        }
        return last + 1;
    }

    /** Moves joint {@code j} onto its limb's centre line in mask {@code on}, across the direction from joint {@code a} to joint {@code b}. */
    private void centre(WorkMask on, int j, int a, int b, double maxHalf) {
        double[] p = {joints[2 * j], joints[2 * j + 1]};
        set(j, CentreLine.snap(on, p, joints[2 * b] - joints[2 * a], joints[2 * b + 1] - joints[2 * a + 1], maxHalf));
    }

    private boolean inside(double[] p) {
        int x = (int) Math.floor(p[0]), y = (int) Math.floor(p[1]);
        return x >= 0 && y >= 0 && x < m.w && y < m.h && m.in[y * m.w + x];
    }

    private void set(int j, double[] p) {
        joints[2 * j] = p[0];
        joints[2 * j + 1] = p[1];
    }

    /** Caps the confidences of the joints from {@code j} on. */
    private void cap(int j, double... most) {
        for (int k = 0; k < most.length; k++) {
            confidence[j + k] = Math.min(confidence[j + k], most[k]);
        }
    }

    private static double[] mid(double[] a, double[] b) {
        return new double[]{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    }

    /**
     * How clearly a measure shows a joint: 0 below {@code threshold - band}, 1 above
     * {@code threshold + band}, smooth between (a measure near its threshold blends the two placements).
     */
    static double evidence(double measure, double threshold, double band) {
        double t = clamp((measure - threshold + band) / (2 * band));
        return t * t * (3 - 2 * t);
    }

    static double clamp(double v) {
        return Math.max(0, Math.min(1, v));
    }
}
