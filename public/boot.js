// Runs before the page paints (a classic script, no module): picks the language and the embed
// layout so the page never flashes in the wrong one. Same rules as src/ui/preferences.ts.
(function () {
  var root = document.documentElement;
  var params = new URLSearchParams(location.search);
  var asked = params.get('lang');
  var stored;
  try {
    stored = localStorage.getItem('lesson.lang');
  } catch {
    stored = null;
  }
  var lang = asked === 'en' || asked === 'pt' ? asked : stored === 'en' ? 'en' : 'pt';
  root.lang = lang === 'en' ? 'en' : 'pt-BR';
  if (params.get('embed') === '1') root.classList.add('embed');
  root.classList.add('js');
})();
