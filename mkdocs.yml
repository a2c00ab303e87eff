# The docs site: `pip install -e ".[docs]" && mkdocs build --strict` (CI runs it), `mkdocs serve` to read it locally.
site_name: overcooked-pz
site_description: Overcooked-AI's kitchen as a PettingZoo environment, with MonTA's real-time human-robot adaptation agents
docs_dir: docs
site_dir: site
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
  palette:
    scheme: default
    primary: indigo
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - The kitchen:
      - Environment: environment.md
      - Layouts and fluency: layouts.md
      - Planning and the task model: planning.md
      - Batched kitchen and PPO: vector.md
      - PPO with a partner: ppo.md
  - Evaluation:
      - Partners and the harness: harness.md
      - Adaptation scenarios and module evaluation: adaptation.md
      - Results:
          - results/index.md
          - Quickstart: results/quickstart.md
          - Held-out kitchens (paper's overall result): results/paper_overall_heldout.md
          - Teaming fluency: results/paper_fluency.md
          - Upper bounds: results/upper_bounds.md
          - Monitors on unseen kitchens: results/monitors.md
          - Free-text adapters: results/free_text_adapters.md
          - PPO partners: results/ppo.md
          - "Learning with people: PPO_BC vs PPO_SP (Carroll et al.)": results/carroll.md
          - Fresh kitchens: results/fresh_kitchens.md
          - Adaptation gain of learned MonTA: results/adaptation_gain.md
          - Kitchens that need both players, and the ceiling: results/needboth.md
          - Human-likeness of partners: results/likeness.md
      - Benchmarks: benchmarks.md
  - Agents:
      - MonTA, SAA and language models: agents.md
      - MonTA parameters: monta.md
      - Training monitors and adapters: training.md
      - Adapter latency: adapter-latency.md
  - People:
      - Browser play and studies: browser.md
      - WebSocket protocol: web-protocol.md
      - Human data: human-data.md
      - Human-like partners: partners.md
  - Reference:
      - Commands: cli.md
      - Repository layout: repository.md
      - Testing: testing.md
      - Security: security.md
      - Troubleshooting: troubleshooting.md
      - Citation and attribution: citation.md
