"""KML export: well-formed KML 2.2 with the features of the GeoJSON."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import adjust
from adjust.output.geojson import to_geojson
from adjust.output.kml import to_kml

pytest.importorskip("pyproj")
NS = {"k": "http://www.opengis.net/kml/2.2"}


def test_kml_holds_the_geojson_features(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/barcelona_port_utm.toml"))
    root = ET.fromstring(to_kml(solution).encode("utf-8"))
    assert root.tag == "{http://www.opengis.net/kml/2.2}kml"
    placemarks = root.findall(".//k:Placemark", NS)
    features = to_geojson(solution)["features"]
    assert len(placemarks) == len(features)
    for placemark, feature in zip(placemarks, features):
        kind = feature["geometry"]["type"]
        text = placemark.find(f".//k:{kind}//k:coordinates", NS).text
        positions = np.array([[float(v) for v in triple.split(",")] for triple in text.split()])
        expected = np.array(feature["geometry"]["coordinates"] if kind != "Polygon"
                            else feature["geometry"]["coordinates"][0]).reshape(-1, 2)
        np.testing.assert_array_equal(positions[:, :2], expected)
        assert np.all(positions[:, 2] == 0)
        if kind == "Polygon":   # KML: the outer boundary closed and counter-clockwise
            x, y = positions[:, 0], positions[:, 1]
            assert np.all(positions[0] == positions[-1]) and np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]) > 0
        data = {d.get("name"): d.find("k:value", NS).text for d in placemark.findall(".//k:Data", NS)}
        assert data["kind"] == feature["properties"]["kind"]
    names = [p.find("k:name", NS).text for p in placemarks]
    assert "photo1: mirador → A" in names and "mirador" in names
