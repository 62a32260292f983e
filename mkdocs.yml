site_name: adjust
site_description: Where was this photograph taken, and how well do we know it — least-squares adjustment for photogrammetry and surveying
docs_dir: docs
site_dir: site
theme:
  name: readthedocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
hooks:
  - docs/hooks.py
exclude_docs: |
  *.py
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - "How-to: your own photo": howto.md
  - Reference:
      - Problem files, command line, Python: usage.md
      - Command-line reference: cli.md
      - Conventions: conventions.md
      - Architecture: architecture.md
  - Theory:
      - Models: models.md
      - Statistics: statistics.md
      - Stereo: stereo.md
      - Validation: validation.md
      - Benchmarks: benchmarks.md
  - Examples gallery: gallery.md
