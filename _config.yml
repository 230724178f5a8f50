# Jupyter Book 1.x configuration for the curvlib companion to Chapter 5.
title: "Curvature of surfaces: the executable companion"
author: curvlib developers
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, book/_ext, ".*", "**/.*", .venv, node_modules, _vendor, curvlib, tests, benchmarks, scripts, README.md, "**.ipynb_checkpoints"]

execute:
  execute_notebooks: cache
  cache: _build/.jupyter_cache
  timeout: 300
  # strict: a cell error or anything a cell writes to stderr (a Python warning,
  # a VTK message) becomes a Sphinx warning, and `-W` turns it into a failure
  raise_on_error: true
  stderr_output: warn
  allow_errors: false

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution
    - html_image

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  use_download_button: true
  home_page_in_navbar: true

latex:
  latex_documents:
    targetname: book.tex

sphinx:
  local_extensions:
    curvlib_book: book/_ext
    curvlib_api: book/_ext
    curvlib_proofs: book/_ext   # definitions and propositions numbered as in the chapter (5.1, ...)
    curvlib_alt: book/_ext      # the cell's mystnb.image.alt on the frames of HTML animations too
  extra_extensions:
    - sphinx_proof
    - sphinx_exercise
    - sphinx.ext.autodoc
    - numpydoc
  config:
    html_context:
      default_mode: auto
    html_theme_options:
      use_download_button: true
      show_toc_level: 2
    # vendored browser assets (MathJax 3, RequireJS, ipywidgets manager) so that
    # the book renders with no network; `make vendor` fills _vendor/
    html_static_path: [_vendor, book/_static]
    html_css_files: [curvlib.css]
    # no search snippets: Sphinx would fetch() every hit's page source, which a
    # browser refuses on file:// (CORS errors); results show titles and links
    html_show_search_summary: false
    # tex-svg.js (ams, newcommand, configmacros and autoload built in) instead of
    # tex-svg-full.js: 170 kB less on every page; an extension a formula needs
    # (\boldsymbol) is loaded on demand from _static/mathjax/input/tex/extensions/
    mathjax_path: mathjax/tex-svg.js
    # RequireJS resolves the widget manager (and the fonts it loads) against
    # _static/ (curvlib-require-config.js), where `make vendor` put them. myst-nb
    # adds these only to a page that saved widget state, and today none does: the
    # live sliders run in the notebooks only (tests/book/test_static_controls.py)
    nb_ipywidgets_js:
      require.min.js: {}
      curvlib-require-config.js: {}
      "@jupyter-widgets/html-manager/dist/embed-amd.js": {}
    mathjax3_config:
      tex:
        tags: ams
        macros:
          R: "\\mathbb{R}"
          II: "\\mathrm{I\\!I}"
          n: "\\mathbf{n}"
    nb_render_markdown_format: myst
    nb_merge_streams: true
    html_extra_path: [_build/.views]
    bibtex_reference_style: author_year
    numpydoc_show_class_members: false
    numpydoc_class_members_toctree: false
    numpydoc_xref_param_type: false
    autodoc_typehints: none
    autodoc_member_order: bysource
    numfig: true
    math_numfig: true
    math_eqref_format: "({number})"
