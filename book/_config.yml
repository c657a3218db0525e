title: "Granular bed erosion by laminar shear: an open reproduction"
author: the derksen-erosion team
copyright: "2026"
only_build_toc_files: true
execute:
  execute_notebooks: force
  timeout: 900
  allow_errors: false
parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]
html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  comments:
    hypothesis: false
    utterances: false
launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
sphinx:
  local_extensions:
    local_mathjax: _ext
  config:
    html_show_copyright: false
    nb_execution_show_tb: true
    # a cell's Markdown output (the tables of every chapter) is parsed as MyST, not CommonMark,
    # which has no tables and would print them as text
    nb_render_markdown_format: myst
    html_theme_options:
      use_download_button: false
      use_fullscreen_button: false
      launch_buttons: {}
      search_bar_text: "Search"
