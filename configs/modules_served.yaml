# overcooked-pz evaluate-modules configs/modules_served.yaml
# An example for a model behind an OpenAI-compatible server (vLLM, llama.cpp server, Ollama, a
# hosted API): the adapters generate a JSON answer that is parsed and repaired (mode: generate),
# the monitor's yes/no is scored from the server's log-probabilities where it returns them (else
# parsed from the reply). Not run by the tests; point base_url at your server first, e.g.
#   vllm serve Qwen/Qwen2.5-7B-Instruct --port 8000
#   OPENAI_API_KEY=none overcooked-pz evaluate-modules configs/modules_served.yaml
out: runs/modules_served
sets:
  - {name: path_adaptation, path: scenarios/path_adaptation}
  - {name: subtask_adaptation, path: scenarios/subtask_adaptation}
  - {name: generated_test, generate: {n: 70, seed: 0, layouts: [monta_18, monta_24]}}
models:
  - name: served
    monitor:
      kind: prompted
      backend: {kind: openai, base_url: "http://127.0.0.1:8000/v1", model: Qwen/Qwen2.5-7B-Instruct}
    subtask_adapter:
      kind: llm
      mode: generate
      backend: {kind: openai, base_url: "http://127.0.0.1:8000/v1", model: Qwen/Qwen2.5-7B-Instruct}
    path_adapter:
      kind: llm
      mode: generate
      backend: {kind: openai, base_url: "http://127.0.0.1:8000/v1", model: Qwen/Qwen2.5-7B-Instruct}
