"""Sector colour choice on synthetic images (the report's three vertical sectors, mean colour, Euclidean distance)."""
import numpy as np
import pytest

from node_a_mission.sectors import closest_sector, sector_means

BG = (200, 200, 200)
RED, GREEN, BLUE = (220, 30, 30), (30, 180, 40), (25, 50, 215)


def scene(colours, width=640, height=480, band=0.35, bg=BG):
    """A grey image with one coloured vertical band (a cylinder) in the middle of each third."""
    img = np.full((height, width, 3), bg, np.uint8)
    third = width // 3
    for i, c in enumerate(colours):
        centre = i * third + third // 2
        half = int(third * band / 2)
        img[height // 3:, centre - half:centre + half] = c
    return img


@pytest.mark.parametrize("order", [(BLUE, GREEN, RED), (RED, GREEN, BLUE), (GREEN, BLUE, RED)])
def test_each_colour_is_found_in_its_sector(order):
    img = scene(order)
    for index, colour in enumerate(order):
        want = {BLUE: (0, 0, 255), GREEN: (0, 255, 0), RED: (255, 0, 0)}[colour]
        got, dist = closest_sector(img, want)
        assert got == index
        assert dist[index] == pytest.approx(min(dist))


def test_half_visible_side_cylinders_still_win():
    """At the landmark the side cylinders are cut by the frame's edges: only part of each band is in view."""
    img = np.full((480, 640, 3), BG, np.uint8)
    img[200:, 0:40] = BLUE            # blue cut off at the left edge
    img[200:, 290:350] = GREEN
    img[200:, 600:640] = RED
    assert closest_sector(img, (0, 0, 255))[0] == 0
    assert closest_sector(img, (0, 255, 0))[0] == 1
    assert closest_sector(img, (255, 0, 0))[0] == 2


def test_means_are_per_sector_left_to_right():
    img = np.zeros((10, 9, 3), np.uint8)
    img[:, 3:6] = (90, 0, 0)
    img[:, 6:] = (0, 0, 30)
    np.testing.assert_allclose(sector_means(img), [[0, 0, 0], [90, 0, 0], [0, 0, 30]])


def test_uneven_width_covers_every_column():
    img = np.zeros((4, 10, 3), np.uint8)
    img[:, 9] = 255   # the last column belongs to the last sector
    means = sector_means(img)
    assert means[2].sum() > 0 and means[0].sum() == 0 and means[1].sum() == 0


@pytest.mark.parametrize("bad", [np.zeros((4, 4)), np.zeros((4, 2, 3)), np.zeros((4, 4, 4))])
def test_bad_images_are_rejected(bad):
    with pytest.raises(ValueError):
        sector_means(bad)


def test_bad_colour_is_rejected():
    with pytest.raises(ValueError):
        closest_sector(scene((RED, GREEN, BLUE)), (1, 2))


def test_margin_is_the_lead_of_the_closest_sector():
    from node_a_mission.sectors import margin
    assert margin([229, 199, 240]) == pytest.approx(30)       # the green cylinder in the middle, as the bench saw it
    assert margin([220, 222, 237]) == pytest.approx(2)        # the frame that chose the wrong cylinder
    assert margin([5, 5, 9]) == 0
    with pytest.raises(ValueError):
        margin([3])


def test_sectors_of_cylinders_in_a_rendered_like_frame_stand_out():
    from node_a_mission.sectors import margin
    img = np.full((48, 90, 3), 120, np.uint8)                   # grey wall, three cylinders as columns
    for k, c in enumerate([(20, 40, 220), (20, 180, 40), (200, 30, 30)]):
        img[20:, k * 30 + 10:k * 30 + 20] = c
    for k, want in enumerate([(0, 0, 255), (0, 255, 0), (255, 0, 0)]):
        index, dist = closest_sector(img, want)
        assert index == k and margin(dist) >= 8
