"""Chromatic adaptation transforms, degree of adaptation, and the Breneman evaluation."""

import numpy as np
import pytest

import chromata as c

colour = pytest.importorskip("colour")

A = c.xy_to_XYZ(c.white_point("A"))
D65 = c.xy_to_XYZ(c.white_point("D65"))


def test_bradford_d65_to_d50_is_lindbloom():
    # B. Lindbloom, "Chromatic Adaptation", brucelindbloom.com: Bradford D65 → D50 with XYZ
    # whites (0.95047, 1, 1.08883) → (0.96422, 1, 0.82521).
    lindbloom = np.array(
        [[1.0478112, 0.0228866, -0.0501270], [0.0295424, 0.9904844, -0.0170491], [-0.0092345, 0.0150436, 0.7521316]]
    )
    m = c.matrix_chromatic_adaptation([0.95047, 1, 1.08883], [0.96422, 1, 0.82521], "Bradford")
    np.testing.assert_allclose(m, lindbloom, atol=1e-7, rtol=0)


# Our names → colour-science's for the same base matrix. (Our "von Kries" and "CMCCAT97" use
# other base matrices than colour-science's; they are compared by passing colour's matrices.)
SAME = ["XYZ Scaling", "Bradford", "Sharp", "CMCCAT2000", "CAT02", "CAT02 Brill 2008", "CAT16", "Bianco 2010", "Bianco PC 2010"]


@pytest.mark.parametrize("name", SAME)
def test_matrices_equal_colour_science(name):
    ours = c.matrix_chromatic_adaptation(A, D65, name)
    theirs = colour.adaptation.matrix_chromatic_adaptation_VonKries(A, D65, transform=name)
    np.testing.assert_allclose(ours, theirs, atol=1e-12, rtol=0)


@pytest.mark.parametrize("theirs", ["Von Kries", "CMCCAT97", "Fairchild"])
def test_same_base_matrix_gives_colour_sciences_result(theirs):
    base = colour.adaptation.CHROMATIC_ADAPTATION_TRANSFORMS[theirs]
    ours = c.matrix_chromatic_adaptation(A, D65, base)
    np.testing.assert_allclose(ours, colour.adaptation.matrix_chromatic_adaptation_VonKries(A, D65, transform=theirs), atol=1e-12)


def test_our_von_kries_and_cmccat97_matrices():
    # von Kries: HPE, equal-energy normalised (Fairchild, Color Appearance Models, eq. 9.2).
    hpe = np.array([[0.3897, 0.6890, -0.0787], [-0.2298, 1.1834, 0.0464], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(c.matrix_chromatic_adaptation(A, D65, "von Kries"), c.matrix_chromatic_adaptation(A, D65, hpe), atol=0)
    # CMCCAT97's linear part is the Bradford matrix.
    np.testing.assert_array_equal(c.matrix_chromatic_adaptation(A, D65, "CMCCAT97"), c.matrix_chromatic_adaptation(A, D65, "Bradford"))


def test_von_kries_form_written_out():
    # M = M_cat⁻¹ · diag(ρD/ρS, γD/γS, βD/βS) · M_cat, constructed here with numpy.
    M = np.array([[0.7328, 0.4296, -0.1624], [-0.7036, 1.6975, 0.0061], [0.0030, 0.0136, 0.9834]])  # CAT02, CIE 159:2004
    expected = np.linalg.inv(M) @ np.diag((M @ D65) / (M @ A)) @ M
    np.testing.assert_allclose(c.matrix_chromatic_adaptation(A, D65, "CAT02"), expected, atol=1e-13)


def test_degree_of_adaptation():
    # CIECAM02 (CIE 159:2004) formula; value stated in the project's RGB/adaptation issue.
    assert float(c.degree_of_adaptation(1.0, 318.31)) == pytest.approx(0.994468780, abs=5e-10)
    np.testing.assert_allclose(c.degree_of_adaptation([1.0, 0.9, 0.8], 60.0), np.array([1.0, 0.9, 0.8]) * (1 - np.exp(-102 / 92) / 3.6))
    # D = 0 leaves XYZ unchanged between whites of equal Y; D in between interpolates the gains.
    np.testing.assert_allclose(c.matrix_chromatic_adaptation(A, D65, "CAT02", degree=0.0), np.eye(3), atol=1e-15)
    M = np.array(colour.adaptation.CHROMATIC_ADAPTATION_TRANSFORMS["CAT02"])
    g = 0.7 * (M @ D65) / (M @ A) + 0.3
    np.testing.assert_allclose(c.matrix_chromatic_adaptation(A, D65, "CAT02", degree=0.7), np.linalg.inv(M) @ np.diag(g) @ M, atol=1e-13)
    with pytest.raises(ValueError, match=r"\[0, 1\]"):
        c.matrix_chromatic_adaptation(A, D65, "CAT02", degree=1.5)


def test_two_step_cat16_equals_colour_science_zhai2018():
    XYZ = np.random.default_rng(0).uniform(0.05, 0.9, (50, 3))
    for d in [(1.0, 1.0), (0.7, 0.9)]:
        ours = c.chromatic_adaptation(XYZ, A, D65, "CAT16 two-step", degree=d)
        theirs = colour.adaptation.chromatic_adaptation_Zhai2018(XYZ, A, D65, D_b=d[0], D_d=d[1], transform="CAT16")
        np.testing.assert_allclose(ours, theirs, atol=1e-14)
    # With full adaptation it equals one-step CAT16.
    np.testing.assert_allclose(c.chromatic_adaptation(XYZ, A, D65, "CAT16 two-step"), c.chromatic_adaptation(XYZ, A, D65, "CAT16"), atol=1e-15)


def test_non_linear_bradford_written_out():
    # Lam (1985) / Luo & Hunt (1998): R, G scaled; B with exponent p = (B_w/B_wr)^0.0834, on
    # luminance-normalised responses.
    M = np.array([[0.8951, 0.2664, -0.1614], [-0.7502, 1.7135, 0.0367], [0.0389, -0.0685, 1.0296]])
    XYZ = np.array([0.3, 0.25, 0.1])
    R = M @ (XYZ / XYZ[1])
    Rw = M @ (A / A[1])
    Rwr = M @ (D65 / D65[1])
    p = (Rw[2] / Rwr[2]) ** 0.0834
    Rc = np.array([Rwr[0] / Rw[0] * R[0], Rwr[1] / Rw[1] * R[1], Rwr[2] / Rw[2] ** p * abs(R[2]) ** p])
    expected = np.linalg.inv(M) @ (Rc * XYZ[1])
    np.testing.assert_allclose(c.chromatic_adaptation(XYZ, A, D65, "Bradford non-linear"), expected, atol=1e-15)
    with pytest.raises(ValueError, match="not a matrix"):
        c.matrix_chromatic_adaptation(A, D65, "Bradford non-linear")


@pytest.mark.parametrize("name", c.CHROMATIC_ADAPTATION_TRANSFORMS)
def test_round_trip_A_to_B_to_A(name):
    XYZ = np.random.default_rng(1).uniform(0.05, 0.9, (200, 3))
    np.testing.assert_allclose(c.chromatic_adaptation(A, "A", "D65", name), D65, atol=1e-12)
    if name == "Bradford non-linear":
        # Not reversible by construction (the output's Y differs from the input's, which the
        # reverse normalises by): the reason CMCCAT2000 replaced CMCCAT97 (Li et al. 2002).
        return
    there = c.chromatic_adaptation(XYZ, "A", "D65", name)
    back = c.chromatic_adaptation(there, "D65", "A", name)
    np.testing.assert_allclose(back, XYZ, atol=1e-12)


def test_white_arguments_and_errors():
    m_xy = c.matrix_chromatic_adaptation(c.white_point("A"), c.white_point("D65"), "CAT16")
    np.testing.assert_allclose(m_xy, c.matrix_chromatic_adaptation("A", "D65", "CAT16"), atol=0)
    np.testing.assert_allclose(m_xy, c.matrix_chromatic_adaptation(A * 100, D65 * 100, "CAT16"), atol=1e-14)
    with pytest.raises(ValueError, match="XYZ Scaling, von Kries, Bradford"):
        c.matrix_chromatic_adaptation(A, D65, "CAT99")
    with pytest.raises(ValueError, match="white"):
        c.matrix_chromatic_adaptation([0.3, 0.3, 0.3, 0.3], D65)
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        c.chromatic_adaptation(np.ones((3, 2)), A, D65)


def test_evaluate_cat_on_breneman():
    results = {name: c.evaluate_cat(name) for name in c.CHROMATIC_ADAPTATION_TRANSFORMS}
    for r in results.values():
        assert set(r["experiments"]) == {"1", "2", "3", "4", "6", "8", "9", "11", "12"}
        assert 0 < r["mean"] < r["max"] < 0.15
    # The sharpened cone spaces predict Breneman's matches better than scaling XYZ directly
    # (the well-known result of the CAT literature, e.g. Fairchild, Color Appearance Models ch. 9).
    for name in ["Bradford", "CAT02", "CAT16"]:
        assert results[name]["mean"] < results["XYZ Scaling"]["mean"]
    # Independent: colour-science's corresponding-chromaticity prediction for von Kries CATs.
    from colour.corresponding import corresponding_chromaticities_prediction

    for name in ["CAT02", "Bradford", "CAT16"]:
        for e in [1, 2, 3, 4, 6, 8, 11, 12]:
            p = corresponding_chromaticities_prediction(e, model="Von Kries", transform=name)
            d = [np.hypot(*(np.array(x.uv_p) - np.array(x.uv_m))) for x in p]
            assert results[name]["experiments"][str(e)]["mean"] == pytest.approx(np.mean(d), abs=1e-12)
            assert results[name]["experiments"][str(e)]["max"] == pytest.approx(np.max(d), abs=1e-12)
    auto = c.evaluate_cat("CAT16", degree="auto")
    assert auto["mean"] != results["CAT16"]["mean"]
    with pytest.raises(ValueError, match="Breneman 1987"):
        c.evaluate_cat("CAT16", dataset="Lam")


def test_cie1994_one_pair_of_fields_equals_fields_per_colour():
    # One pair of fields takes the core's build-once path (powers vectorised per cone channel);
    # fields given per colour run row by row. Both must give the same bits, in every shape.
    rng = np.random.default_rng(11)
    xy_o1, xy_o2 = np.array([0.4476, 0.4074]), np.array([0.3127, 0.3290])
    for shape in [(3,), (1, 3), (257, 3), (4, 5, 3)]:
        XYZ = rng.uniform(-0.05, 1.0, shape)
        one = c.chromatic_adaptation_CIE1994(XYZ, xy_o1, xy_o2, 0.2, 1000, 300, 1)
        each = c.chromatic_adaptation_CIE1994(XYZ, xy_o1, xy_o2, np.full(shape[:-1], 0.2), 1000, 300, 1)
        assert one.shape == XYZ.shape
        np.testing.assert_array_equal(one, each)
    # colour-science 0.4.7's test vector (colour/adaptation/tests/test_cie1994.py, ÷ 100).
    np.testing.assert_allclose(
        c.chromatic_adaptation_CIE1994([0.28, 0.2126, 0.0527], xy_o1, xy_o2, 0.20, 1000, 1000),
        [0.2403379521, 0.2115621214, 0.1764301199], atol=1e-9)


def test_vk20_conditions_and_the_cat16_inverse_under_colours_names():
    import colour.adaptation as ca

    assert set(c.CONDITIONS_DEGREE_OF_ADAPTATION_VK20) == set(ca.CONDITIONS_DEGREE_OF_ADAPTATION_VK20)
    for name, d in ca.CONDITIONS_DEGREE_OF_ADAPTATION_VK20.items():
        assert c.CONDITIONS_DEGREE_OF_ADAPTATION_VK20[name] == (d.D_n, d.D_r, d.D_p)
    np.testing.assert_allclose(c.CAT_CAT16_INVERSE @ c.CAT_CAT16, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(c.CAT_CAT16_INVERSE, ca.CAT_CAT16_INVERSE, rtol=0, atol=1e-15)
