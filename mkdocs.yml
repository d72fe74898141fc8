# The documentation site: the guides in docs/ and an API reference generated from the Python
# package's docstrings (mkdocstrings, numpy style). Built without warnings by the test suite
# (tests/test_docs.py: `mkdocs build --strict`); `mkdocs serve` to read it locally.
site_name: chromata
site_description: Colour science around light sources — exact to the CIE standards, and fast.
docs_dir: docs
strict: true
nav:
  - Home: index.md
  - User guide: guide.md
  - Accuracy: accuracy.md
  - Benchmarks: benchmarks.md
  - Reliability: reliability.md
  - API reference:
      - Spectra: api/spectral.md
      - Colorimetry: api/colorimetry.md
      - Colour temperature: api/temperature.md
      - RGB colour spaces: api/rgb.md
      - Chromatic adaptation: api/adaptation.md
      - Spectrum from colour: api/upsampling.md
      - Images: api/image.md
      - Camera raw: api/camera.md
      - Raw files: api/raw.md
      - Light-source quality: api/quality.md
      - Plotting: api/plotting.md
      - Dask: api/dask.md
      - Demo: api/demo.md
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
