// The sweep report's self-test: with "#selftest" in the URL the page checks
// that every figure is drawn with a size, that the tables hold numbers, and
// writes its verdict into #selftest-result. No library, no network.
(function () {
  'use strict';
  if (window.location.hash !== '#selftest') return;
  var svgs = document.querySelectorAll('figure svg');
  var sized = 0;
  svgs.forEach(function (s) { var b = s.getBoundingClientRect(); if (b.width > 100 && b.height > 100) sized += 1; });
  var cells = document.querySelectorAll('table.stats td.num');
  var numbers = 0;
  cells.forEach(function (c) { if (/^-?[0-9]/.test(c.textContent) || c.textContent === '—') numbers += 1; });
  var maps = document.querySelectorAll('table.map').length;
  var errors = window.__reportErrors || [];
  var ok = svgs.length > 0 && sized === svgs.length && cells.length > 0 && numbers === cells.length && errors.length === 0;
  var out = document.getElementById('selftest-result');
  out.hidden = false;
  out.textContent = 'SELFTEST ' + (ok ? 'PASS' : 'FAIL') + ' figures ' + sized + '/' + svgs.length + '; numeric cells ' + numbers + '/' + cells.length +
    '; maps ' + maps + '; errors: ' + (errors.length ? errors.join(' | ') : 'none');
})();
