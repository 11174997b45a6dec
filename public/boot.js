// Runs before the page paints (a classic script, no module): picks the language, the embed layout
// and present mode, so the page never flashes in the wrong one. Same rules as src/ui/shell/preferences.ts
// (the language) and mountPresentMode in src/ui/shell/shell.ts (present mode, kept for the tab).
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
  var embedded = params.get('embed') === '1';
  if (embedded) root.classList.add('embed');
  try {
    // A teacher going through the slides in present mode: the next slide paints in it at once.
    // Only on slide pages (vite-plugins/slide.html marks them), where the module gives the ways out.
    if (
      !embedded &&
      root.hasAttribute('data-slide') &&
      sessionStorage.getItem('lesson.present') === '1'
    ) {
      root.classList.add('presenting');
      // Should the module not start (a script error), the text is not left hidden.
      addEventListener('load', function () {
        if (!document.querySelector('.leave-present')) root.classList.remove('presenting');
      });
    }
  } catch {
    // Storage disabled: present mode lasts for one page, as the module has it.
  }
  root.classList.add('js');
})();
