# trishake-web: its command line, its JSON against trishake status, bad
# requests, aborts, and the page in headless chromium (playwright-core from npm).
tsk_add_shell_tests(web NAMES usage api abort)
tsk_add_shell_tests(web SERIAL TIMEOUT 150 NAMES page ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-monitor.png")
# Two gateways one after the other, a browser for each.
tsk_add_shell_tests(web SERIAL TIMEOUT 240 NAMES page_abort ENV
  "TSWEB_NODE_MODULES=${PROJECT_SOURCE_DIR}/clients/web/node_modules"
  "TSWEB_SCREENSHOT=${CMAKE_BINARY_DIR}/web-abort.png")
# Under DDS Security, with the test PKI that tests/security makes.
tsk_add_shell_tests(web TIMEOUT 120 NAMES secure_abort ENV
  "TRISHAKE_PKI=${CMAKE_BINARY_DIR}/tests/security/pki/main")
set_tests_properties(web_secure_abort PROPERTIES FIXTURES_REQUIRED sec_pki)
