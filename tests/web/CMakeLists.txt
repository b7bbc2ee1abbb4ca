# trishake-web: its command line, its JSON against trishake status, bad
# requests, and the page in headless chromium (playwright-core from npm).
tsk_add_shell_tests(web NAMES usage api)
tsk_add_shell_tests(web SERIAL TIMEOUT 150 NAMES page ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-monitor.png")
